#include "pipeline/edit/time_window.h"

#include <cmath>
#include <string>

#include "pipeline/model/error.h"

namespace tvm {

double TimeWindow::weight(int frame, int editedFrame) const {
  if (shape == WindowShape::All || frame == editedFrame) return 1.0;
  if (!(halfWidth > 0)) return 0.0;
  const double x = std::abs(static_cast<double>(frame) - editedFrame) / halfWidth;
  switch (shape) {
    case WindowShape::Gaussian:
      return std::exp(std::log(0.01) * x * x);
    case WindowShape::Linear:
      return x < 1 ? 1 - x : 0.0;
    case WindowShape::SmoothBump:
      return x < 1 ? std::exp(1 - 1 / (1 - x * x)) : 0.0;
    case WindowShape::All:
      break;
  }
  return 1.0;
}

const EnumNames<WindowShape>& windowShapeNames() {
  static constexpr EnumName<WindowShape> kNames[] = {{WindowShape::All, "all"},
                                                     {WindowShape::Gaussian, "gaussian"},
                                                     {WindowShape::Linear, "linear"},
                                                     {WindowShape::SmoothBump, "smooth-bump"}};
  static constexpr EnumNames<WindowShape> kTable{"time window", kNames, {}};
  return kTable;
}

std::string_view toString(WindowShape shape) {
  return windowShapeNames().name(shape);
}

WindowShape windowShapeFromString(std::string_view name) {
  return windowShapeNames().parse(name);
}

}  // namespace tvm
