#pragma once
// Dragging a 3D point with the mouse: the point moves in the plane through it that faces
// the camera (it keeps its depth), optionally only along one world axis.
#include <Eigen/Core>

class vtkRenderer;

namespace tvm {

// World → VTK display pixels (x, y up, z the depth buffer value).
Eigen::Vector3d worldToDisplay(vtkRenderer* renderer, const Eigen::Vector3d& world);
// VTK display pixels with a depth → world.
Eigen::Vector3d displayToWorld(vtkRenderer* renderer, const Eigen::Vector3d& display);

class ViewPlaneDrag {
 public:
  // Starts at display position (x, y) on `anchor` (the dragged point, world).
  ViewPlaneDrag(vtkRenderer* renderer, const Eigen::Vector3d& anchor, double x, double y);

  // The world translation of the point for the mouse at (x, y). `axis` 0, 1, 2 keeps only
  // the motion along world x, y or z; −1 keeps the whole in-plane motion.
  Eigen::Vector3d translation(double x, double y, int axis = -1) const;

 private:
  vtkRenderer* renderer_;
  double depth_;
  Eigen::Vector3d start_;  // world point under the press at the anchor's depth
};

}  // namespace tvm
