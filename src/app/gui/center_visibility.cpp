#include "app/gui/center_visibility.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <Eigen/Geometry>
#include <cmath>

#include "app/gui/viewer_model.h"
#include "widgets/mesh_presenter.h"

namespace tvm {

bool segmentCrossesSurface(const Points& vertices, const Triangles& triangles,
                           const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  // Möller–Trumbore on the segment's parameter t in (0, 1); a center on the surface itself
  // (t ≈ 1) is not hidden by it.
  constexpr double kEnd = 1.0 - 1e-6;
  const Eigen::Vector3d direction = to - from;
  for (Eigen::Index f = 0; f < triangles.rows(); ++f) {
    const Eigen::Vector3d a = vertices.row(triangles(f, 0)).transpose().cast<double>();
    const Eigen::Vector3d b = vertices.row(triangles(f, 1)).transpose().cast<double>();
    const Eigen::Vector3d c = vertices.row(triangles(f, 2)).transpose().cast<double>();
    const Eigen::Vector3d ab = b - a, ac = c - a;
    const Eigen::Vector3d p = direction.cross(ac);
    const double det = ab.dot(p);
    if (std::abs(det) < 1e-300) continue;  // parallel to the triangle
    const Eigen::Vector3d s = from - a;
    const double u = s.dot(p) / det;
    if (u < 0.0 || u > 1.0) continue;
    const Eigen::Vector3d q = s.cross(ab);
    const double v = direction.dot(q) / det;
    if (v < 0.0 || u + v > 1.0) continue;
    const double t = ac.dot(q) / det;
    if (t > 0.0 && t < kEnd) return true;
  }
  return false;
}

CenterVisibility::CenterVisibility(const ViewerModel& model, const MeshPresenter& mesh,
                                   vtkRenderer* renderer)
    : model_(model), mesh_(mesh), renderer_(renderer) {}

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
  return !segmentCrossesSurface(frame->vertices, frame->triangles, from, at);
}

}  // namespace tvm
