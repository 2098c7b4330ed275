#include "app/gui/center_visibility.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <Eigen/Core>

#include "app/gui/surface_segment_index.h"
#include "app/gui/viewer_model.h"
#include "widgets/mesh_presenter.h"

namespace tvm {

CenterVisibility::CenterVisibility(const ViewerModel& model, const MeshPresenter& mesh,
                                   vtkRenderer* renderer)
    : model_(model), mesh_(mesh), renderer_(renderer) {
  const auto stale = [this] { index_.reset(); };
  QObject::connect(&model, &ViewerModel::sequenceChanged, &watcher_, stale);
  QObject::connect(&model, &ViewerModel::framesReplaced, &watcher_, stale);
  QObject::connect(&model, &ViewerModel::currentFrameChanged, &watcher_, stale);
}

CenterVisibility::~CenterVisibility() = default;

bool CenterVisibility::isDrawn(int center) const {
  if (!model_.centersVisible()) return false;
  const Frame* frame = model_.frame();
  if (!frame || !frame->centers || center < 0 || center >= frame->centers->rows()) return false;
  const Eigen::Vector3d at = frame->centers->row(center).transpose().cast<double>();
  vtkCamera* camera = renderer_->GetActiveCamera();
  double position[3], projection[3];
  camera->GetPosition(position);
  camera->GetDirectionOfProjection(projection);
  const Eigen::Vector3d eye(position[0], position[1], position[2]);
  const Eigen::Vector3d forward(projection[0], projection[1], projection[2]);
  const double depth = (at - eye).dot(forward);
  if (depth <= 0.0) return false;  // behind the camera
  // A see-through or hidden mesh hides nothing: the centers show through it.
  if (!mesh_.isVisible() || mesh_.effectiveOpacity() < 1.0) return true;
  // The line of sight: from the eye, or along the view direction in a parallel view.
  const Eigen::Vector3d from = camera->GetParallelProjection() ? at - depth * forward : eye;
  if (!index_) index_ = std::make_unique<SurfaceSegmentIndex>(frame->vertices, frame->triangles);
  return !index_->crosses(from, at);
}

}  // namespace tvm
