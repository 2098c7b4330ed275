#pragma once
// Rotating or scaling about a pivot with the mouse, as DCC tools do: the angle is how far the
// mouse turned around the pivot's screen position since the press (counter-clockwise on
// screen is positive), the factor is the mouse's distance from the pivot on screen over its
// distance at the press. The rotation axis is the view axis through the pivot, pointing at
// the viewer, so a positive angle turns the scene counter-clockwise as seen.
#include <Eigen/Core>

class vtkRenderer;

namespace tvm {

class PivotDrag {
 public:
  // Starts at display position (x, y) (VTK pixels, y up) with the pivot at `pivot` (world).
  PivotDrag(vtkRenderer* renderer, const Eigen::Vector3d& pivot, double x, double y);

  // The pivot's display position when the drag began.
  const Eigen::Vector2d& pivotOnScreen() const { return pivotOnScreen_; }
  // Unit world axis from the pivot towards the camera.
  const Eigen::Vector3d& axis() const { return axis_; }
  // Radians, counter-clockwise on screen positive, unwrapped across calls so a drag that
  // circles past half a turn keeps going instead of jumping by 2π.
  double angle(double x, double y);
  // Screen distance ratio (a press on the pivot itself counts from a minimum distance).
  double factor(double x, double y) const;

  // The press must be this far from the pivot on screen for a stable angle and factor.
  static constexpr double minimumPixels = 6.0;

 private:
  Eigen::Vector2d pivotOnScreen_;
  Eigen::Vector3d axis_;
  double startAngle_, startDistance_;
  double lastAngle_ = 0;
};

}  // namespace tvm
