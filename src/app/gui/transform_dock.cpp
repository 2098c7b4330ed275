#include "app/gui/transform_dock.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "app/gui/edit_controller.h"
#include "app/gui/edit_input.h"
#include "app/gui/transform_values.h"
#include "app/gui/viewer_model.h"
#include "widgets/transform_panel.h"
#include "widgets/vtk_viewport.h"

namespace tvm {

TransformDock::TransformDock(EditController& edit, ViewerModel& model, VtkViewport& viewport,
                             QWidget* parent)
    : QDockWidget(tr("Transform"), parent),
      edit_(edit),
      model_(model),
      viewport_(viewport),
      panel_(new TransformPanel(this)) {
  setObjectName(QStringLiteral("transform"));
  setWidget(panel_);
  connect(panel_, &TransformPanel::applyRequested, this, [this](const TransformValues& values) {
    double direction[3];
    viewport_.renderer()->GetActiveCamera()->GetDirectionOfProjection(direction);
    const Eigen::Vector3f towardsViewer =
        -Eigen::Vector3d(direction[0], direction[1], direction[2]).cast<float>();
    const int center = edit_.selectedCenter();
    if (!edit_.canEdit() || center < 0) return;
    if (const std::optional<Operation> operation = operationOf(values, center, towardsViewer))
      edit_.commit(edit_.strokeOf(*operation));
  });
  for (auto signal : {&EditController::historyChanged, &EditController::sessionChanged})
    connect(&edit_, signal, this, &TransformDock::refresh);
  connect(&edit_, &EditController::selectionChanged, this, &TransformDock::refresh);
  connect(&edit_, &EditController::editingEnabledChanged, this, &TransformDock::refresh);
  for (auto signal : {&EditInput::previewChanged, &EditInput::dragEnded})
    connect(&edit_.input(), signal, this, &TransformDock::refresh);
  connect(&edit_.input(), &EditInput::toolChanged, this, &TransformDock::refresh);
  connect(&model_, &ViewerModel::currentFrameChanged, this, &TransformDock::refresh);
  refresh();
}

void TransformDock::refresh() {
  // The document belongs to the worker while a job runs.
  panel_->setValues(panelValues(edit_.isBusy() ? nullptr : edit_.document(), edit_.input().tool()));
  const int center = edit_.selectedCenter();
  if (!edit_.hasSession()) {
    panel_->setTarget(tr("No editing session"), false);
  } else if (center < 0) {
    panel_->setTarget(tr("Select a center to type a transform"), false);
  } else {
    panel_->setTarget(tr("Center %1 in frame %2").arg(center).arg(model_.currentFrame()),
                      edit_.canEdit());
  }
}

}  // namespace tvm
