#include "widgets/pivot_drag.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "widgets/view_plane_drag.h"

namespace tvm {

PivotDrag::PivotDrag(vtkRenderer* renderer, const Eigen::Vector3d& pivot, double x, double y) {
  const Eigen::Vector3d display = worldToDisplay(renderer, pivot);
  pivotOnScreen_ = display.head<2>();
  vtkCamera* camera = renderer->GetActiveCamera();
  if (camera->GetParallelProjection()) {
    double direction[3];
    camera->GetDirectionOfProjection(direction);
    axis_ = -Eigen::Vector3d(direction[0], direction[1], direction[2]);
  } else {
    // In perspective the line of sight through the pivot: the pivot stays put on screen and
    // the points around it turn about it.
    double eye[3];
    camera->GetPosition(eye);
    axis_ = Eigen::Vector3d(eye[0], eye[1], eye[2]) - pivot;
  }
  axis_.normalize();
  const Eigen::Vector2d d = Eigen::Vector2d(x, y) - pivotOnScreen_;
  startAngle_ = std::atan2(d.y(), d.x());
  startDistance_ = std::max(d.norm(), minimumPixels);
}

double PivotDrag::angle(double x, double y) {
  const Eigen::Vector2d d = Eigen::Vector2d(x, y) - pivotOnScreen_;
  if (d.norm() < 1e-9) return lastAngle_;  // on the pivot: no direction, keep the last angle
  double a = std::atan2(d.y(), d.x()) - startAngle_;
  // The turn nearest the previous one, so the angle grows past ±π continuously.
  constexpr double turn = 2.0 * std::numbers::pi;
  a -= turn * std::round((a - lastAngle_) / turn);
  lastAngle_ = a;
  return a;
}

double PivotDrag::factor(double x, double y) const {
  const double distance = (Eigen::Vector2d(x, y) - pivotOnScreen_).norm();
  return std::max(distance, 1e-3 * startDistance_) / startDistance_;
}

}  // namespace tvm
