#pragma once
// The transform panel's typed values and the operations they stand for, both ways: the
// values of a stroke (the one dragged, else the last one) to show, and the operation on a
// center that typed values ask for.
#include <Eigen/Core>
#include <optional>

#include "pipeline/edit/edit_document.h"
#include "widgets/transform_panel.h"

namespace tvm {

// The values the panel shows for `operation`; `fallback` names the tool when the operation
// is none of the panel's (a rigid edit from a reference file).
TransformValues valuesOf(const Operation& operation, EditTool fallback);
// What the panel shows with `tool` chosen: the open drag's values, else the last edit's
// when it was made with that tool, else the identity of the tool.
TransformValues panelValues(const EditDocument* document, EditTool tool);
// The operation typed `values` ask for on `center`; `viewAxis` (towards the viewer) is the
// axis of a View rotation. None when it would move nothing or the tool edits no centers.
std::optional<Operation> operationOf(const TransformValues& values, int center,
                                     const Eigen::Vector3f& viewAxis);

}  // namespace tvm
