#include "pipeline/edit/history_text.h"

#include <algorithm>
#include <cstdio>

namespace tvm {

namespace {

// As printf's %g: six significant digits, no trailing zeros.
std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

}  // namespace

std::string historyText(const Stroke& stroke) {
  const Falloff& falloff = stroke.brush.falloff;
  std::string line = describe(stroke);
  line += " · ";
  line += toString(falloff.shape);
  if (falloff.shape != FalloffShape::Constant) line += " r " + number(falloff.radius);
  line += ", strength " + number(stroke.brush.strength);
  if (stroke.brush.affinityAware) line += ", affinity";
  if (stroke.brush.noFold) line += ", no folds";
  const auto painted = std::count_if(stroke.brush.paint.begin(), stroke.brush.paint.end(),
                                     [](float w) { return w < 1.0f; });
  if (painted > 0) line += ", " + std::to_string(painted) + " painted";
  if (!stroke.brush.locked.empty())
    line += ", " + std::to_string(stroke.brush.locked.size()) + " locked";
  line += " · ";
  line += toString(stroke.carry.method);
  line += " carry, " + std::to_string(stroke.carry.neighbors) + " neighbours";
  if (stroke.carry.window.shape != WindowShape::All) {
    line += " · window ";
    line += toString(stroke.carry.window.shape);
    line += " " + number(stroke.carry.window.halfWidth);
  }
  return line;
}

std::string maskStepText(std::string_view label, int changedCenters) {
  std::string line(label);
  line += " (" + std::to_string(changedCenters) + (changedCenters == 1 ? " center)" : " centers)");
  return line;
}

}  // namespace tvm
