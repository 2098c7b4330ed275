#include "app/gui/transform_values.h"

#include <numbers>

namespace tvm {

namespace {

float degrees(float radians) {
  return radians * 180.0f / std::numbers::pi_v<float>;
}

}  // namespace

TransformValues valuesOf(const Operation& operation, EditTool fallback) {
  TransformValues v;
  v.tool = fallback;
  if (const auto* move = std::get_if<TranslateCenter>(&operation)) {
    v.tool = EditTool::Move;
    v.translation = move->translation;
  } else if (const auto* moves = std::get_if<TranslateCenters>(&operation)) {
    v.tool = EditTool::Move;
    v.translation = moves->translation;
  } else if (const auto* rotate = std::get_if<RotateAbout>(&operation)) {
    v.tool = EditTool::Rotate;
    v.angleDegrees = degrees(rotate->angle);
    const Eigen::Vector3f axis = rotate->axis.normalized();
    v.axis = TransformValues::Axis::View;
    for (int a = 0; a < 3; ++a)
      if (axis == Eigen::Vector3f::Unit(a)) v.axis = static_cast<TransformValues::Axis>(a);
  } else if (const auto* scale = std::get_if<ScaleAbout>(&operation)) {
    v.tool = EditTool::Scale;
    v.factor = scale->factor;
  }
  return v;
}

TransformValues panelValues(const EditDocument* document, EditTool tool) {
  if (document && document->isDragging()) return valuesOf(document->dragStroke().operation, tool);
  if (document) {
    const std::vector<Stroke> log = document->log();
    if (!log.empty()) {
      const TransformValues v = valuesOf(log.back().operation, tool);
      if (v.tool == tool) return v;
    }
  }
  TransformValues v;
  v.tool = tool;
  return v;
}

std::optional<Operation> operationOf(const TransformValues& values, int center,
                                     const Eigen::Vector3f& viewAxis) {
  Operation operation;
  switch (values.tool) {
    case EditTool::Move:
      operation = TranslateCenter{center, values.translation};
      break;
    case EditTool::Rotate: {
      RotateAbout rotate;
      rotate.axis = values.axis == TransformValues::Axis::View
                        ? viewAxis
                        : Eigen::Vector3f::Unit(static_cast<int>(values.axis));
      rotate.angle = values.angleDegrees * std::numbers::pi_v<float> / 180.0f;
      rotate.pivotCenter = center;
      operation = rotate;
      break;
    }
    case EditTool::Scale:
      operation = ScaleAbout{center, values.factor};
      break;
    case EditTool::Paint:
      return std::nullopt;
  }
  if (movesNothing(operation)) return std::nullopt;
  return operation;
}

}  // namespace tvm
