#pragma once
// The rows of the history list: a stroke with the parameters that shaped it, and a mask
// step with how many centers it changed.
#include <string>
#include <string_view>

#include "pipeline/edit/operation.h"

namespace tvm {

// "translate center 12 in frame 0 by (…) · gaussian r 0.3, strength 1 · rigid carry, 8
// neighbours" (the window when it is not the whole sequence; painted and locked counts).
std::string historyText(const Stroke& stroke);
// "Paint weights 0.5 (12 centers)".
std::string maskStepText(std::string_view label, int changedCenters);

}  // namespace tvm
