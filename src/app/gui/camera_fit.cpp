#include "app/gui/camera_fit.h"

#include <limits>

#include "app/gui/viewer_model.h"
#include "widgets/vtk_viewport.h"

namespace tvm {

void fitCameraTo(VtkViewport& viewport, const ViewerModel& model, bool wholeSequence) {
  const Sequence* sequence = model.sequence().get();
  if (!sequence || sequence->frames.empty()) {
    viewport.resetCamera();
    return;
  }
  Eigen::Vector3f low = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  Eigen::Vector3f high = Eigen::Vector3f::Constant(std::numeric_limits<float>::lowest());
  auto include = [&](const Frame& frame) {
    if (frame.vertices.rows() == 0) return;
    low = low.cwiseMin(Eigen::Vector3f(frame.vertices.colwise().minCoeff()));
    high = high.cwiseMax(Eigen::Vector3f(frame.vertices.colwise().maxCoeff()));
  };
  if (wholeSequence) {
    for (const Frame& frame : sequence->frames)
      include(frame);
  } else if (const Frame* current = model.frame()) {
    include(*current);
  }
  if ((low.array() > high.array()).any()) {
    viewport.resetCamera();
    return;
  }
  const double bounds[6] = {low.x(), high.x(), low.y(), high.y(), low.z(), high.z()};
  viewport.resetCamera(bounds);
}

}  // namespace tvm
