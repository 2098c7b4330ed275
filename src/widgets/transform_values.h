#pragma once
// A stroke's values as numbers, as the transform dock shows and takes them: the translation
// of a move, the angle (and axis) of a rotation, the factor of a scale. Qt-free; it stays
// beside the viewport's tools (edit_tool.h), whose tool it names.
#include <Eigen/Core>

#include "widgets/edit_tool.h"

namespace tvm {

struct TransformValues {
  EditTool tool = EditTool::Move;
  Eigen::Vector3f translation = Eigen::Vector3f::Zero();
  float angleDegrees = 0;
  // The rotation axis: world x, y, z, or the view axis (towards the viewer).
  enum class Axis { X, Y, Z, View } axis = Axis::View;
  float factor = 1;
};

}  // namespace tvm
