#include "widgets/view_plane_drag.h"

#include <vtkRenderer.h>

namespace tvm {

Eigen::Vector3d worldToDisplay(vtkRenderer* renderer, const Eigen::Vector3d& world) {
  renderer->SetWorldPoint(world.x(), world.y(), world.z(), 1.0);
  renderer->WorldToDisplay();
  double display[3];
  renderer->GetDisplayPoint(display);
  return {display[0], display[1], display[2]};
}

Eigen::Vector3d displayToWorld(vtkRenderer* renderer, const Eigen::Vector3d& display) {
  renderer->SetDisplayPoint(display.x(), display.y(), display.z());
  renderer->DisplayToWorld();
  double world[4];
  renderer->GetWorldPoint(world);
  const double w = world[3] != 0.0 ? world[3] : 1.0;
  return {world[0] / w, world[1] / w, world[2] / w};
}

ViewPlaneDrag::ViewPlaneDrag(vtkRenderer* renderer, const Eigen::Vector3d& anchor, double x,
                             double y)
    : renderer_(renderer) {
  depth_ = worldToDisplay(renderer, anchor).z();
  start_ = displayToWorld(renderer, {x, y, depth_});
}

Eigen::Vector3d ViewPlaneDrag::translation(double x, double y, int axis) const {
  const Eigen::Vector3d t = displayToWorld(renderer_, {x, y, depth_}) - start_;
  if (axis < 0 || axis > 2) return t;
  // The in-plane motion's component along the axis: simple, and stable when the axis
  // points almost at the camera (it then barely moves, instead of jumping).
  Eigen::Vector3d constrained = Eigen::Vector3d::Zero();
  constrained[axis] = t[axis];
  return constrained;
}

}  // namespace tvm
