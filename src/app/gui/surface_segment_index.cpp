#include "app/gui/surface_segment_index.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkIdList.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStaticCellLocator.h>
#include <vtkTypeInt32Array.h>

#include <Eigen/Geometry>
#include <cmath>

namespace tvm {

bool segmentCrossesTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                            const Eigen::Vector3d& c, const Eigen::Vector3d& from,
                            const Eigen::Vector3d& to) {
  // Möller–Trumbore on the segment's parameter t in (0, 1); a center on the surface itself
  // (t ≈ 1) is not hidden by it.
  constexpr double kEnd = 1.0 - 1e-6;
  const Eigen::Vector3d direction = to - from;
  const Eigen::Vector3d ab = b - a, ac = c - a;
  const Eigen::Vector3d p = direction.cross(ac);
  const double det = ab.dot(p);
  if (std::abs(det) < 1e-300) return false;  // parallel to the triangle
  const Eigen::Vector3d s = from - a;
  const double u = s.dot(p) / det;
  if (u < 0.0 || u > 1.0) return false;
  const Eigen::Vector3d q = s.cross(ab);
  const double v = direction.dot(q) / det;
  if (v < 0.0 || u + v > 1.0) return false;
  const double t = ac.dot(q) / det;
  return t > 0.0 && t < kEnd;
}

namespace {

Eigen::Vector3d corner(const Points& vertices, const Triangles& triangles, Eigen::Index f, int k) {
  return vertices.row(triangles(f, k)).transpose().cast<double>();
}

}  // namespace

bool segmentCrossesSurface(const Points& vertices, const Triangles& triangles,
                           const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
    if (segmentCrossesTriangle(corner(vertices, triangles, f, 0), corner(vertices, triangles, f, 1),
                               corner(vertices, triangles, f, 2), from, to))
      return true;
  return false;
}

SurfaceSegmentIndex::SurfaceSegmentIndex(const Points& vertices, const Triangles& triangles)
    : vertices_(vertices), triangles_(triangles) {
  if (triangles_.rows() == 0) return;
  diagonal_ =
      (vertices_.colwise().maxCoeff() - vertices_.colwise().minCoeff()).cast<double>().norm();
  auto coordinates = vtkSmartPointer<vtkFloatArray>::New();
  coordinates->SetNumberOfComponents(3);
  coordinates->SetArray(vertices_.data(), vertices_.size(), /*save (do not free)=*/1);
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(coordinates);
  auto connectivity = vtkSmartPointer<vtkTypeInt32Array>::New();
  connectivity->SetArray(triangles_.data(), triangles_.size(), /*save=*/1);
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(3, connectivity);
  mesh_ = vtkSmartPointer<vtkPolyData>::New();
  mesh_->SetPoints(points);
  mesh_->SetPolys(cells);
  locator_ = vtkSmartPointer<vtkStaticCellLocator>::New();
  locator_->SetDataSet(mesh_);
  locator_->BuildLocator();
  candidates_ = vtkSmartPointer<vtkIdList>::New();
}

SurfaceSegmentIndex::~SurfaceSegmentIndex() = default;

bool SurfaceSegmentIndex::crossesTriangle(Eigen::Index triangle, const Eigen::Vector3d& from,
                                          const Eigen::Vector3d& to) const {
  return segmentCrossesTriangle(corner(vertices_, triangles_, triangle, 0),
                                corner(vertices_, triangles_, triangle, 1),
                                corner(vertices_, triangles_, triangle, 2), from, to);
}

bool SurfaceSegmentIndex::crosses(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const {
  if (!locator_) return false;
  const double length = (to - from).norm();
  if (!(length > 0.0)) return false;  // no segment: nothing between its ends
  // The locator walks the bins the segment passes. The query runs past both ends by a
  // thousandth of the mesh's size, so an end lying on a bin face (where rounding could stop
  // the walk one bin short) cannot drop a triangle: extra candidates are harmless, the
  // exact test below decides.
  const Eigen::Vector3d reach = (to - from) * (1e-3 * diagonal_ / length);
  const Eigen::Vector3d start = from - reach, end = to + reach;
  candidates_->Reset();
  locator_->FindCellsAlongLine(start.data(), end.data(), 1e-6 * diagonal_, candidates_);
  for (vtkIdType i = 0; i < candidates_->GetNumberOfIds(); ++i)
    if (crossesTriangle(candidates_->GetId(i), from, to)) return true;
  return false;
}

}  // namespace tvm
