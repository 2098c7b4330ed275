#pragma once
// How strongly an edit of one frame reaches another: a factor in [0, 1], exactly 1 at the
// edited frame, never negative, infinite or NaN.
#include <string_view>

#include "pipeline/model/enum_names.h"

namespace tvm {

enum class WindowShape {
  All,        // every frame fully (the published behaviour, the default)
  Gaussian,   // exp(ln(0.01) (Δ/h)²): 0.01 at h frames away
  Linear,     // 1 − |Δ|/h, 0 beyond h
  SmoothBump  // exp(1 − 1/(1 − (Δ/h)²)) inside h, 0 beyond: C∞ and compact
};

struct TimeWindow {
  WindowShape shape = WindowShape::All;
  double halfWidth = 0;  // h, in frames; h ≤ 0 means the edited frame only (except All)

  double weight(int frame, int editedFrame) const;
};

const EnumNames<WindowShape>& windowShapeNames();
std::string_view toString(WindowShape shape);
WindowShape windowShapeFromString(std::string_view name);  // throws Error

}  // namespace tvm
