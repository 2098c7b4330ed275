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
  return segmentCrossesTriangle(vertices_, triangles_, triangle, from, to);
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
