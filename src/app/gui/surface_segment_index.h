#pragma once
// Does a segment cross a triangle mesh? The paint tool asks it for the line of sight to each
// center it may reach (center_visibility.h). Testing every triangle costs ~30 ms per mouse
// move at 200k triangles; SurfaceSegmentIndex bins the triangles once (VTK's
// vtkStaticCellLocator) and tests only those in the bins the segment passes. The locator
// only proposes candidates: the answer is the same exact test as the brute force
// segmentCrossesSurface, so both agree triangle for triangle.
#include <vtkSmartPointer.h>

#include <Eigen/Core>

#include "pipeline/model/geometry.h"
#include "pipeline/model/segment_crossing.h"

class vtkIdList;
class vtkPolyData;
class vtkStaticCellLocator;

namespace tvm {

class SurfaceSegmentIndex {
 public:
  // Copies the mesh (the shown frame may be replaced in place after an edit).
  SurfaceSegmentIndex(const Points& vertices, const Triangles& triangles);
  ~SurfaceSegmentIndex();
  SurfaceSegmentIndex(const SurfaceSegmentIndex&) = delete;
  SurfaceSegmentIndex& operator=(const SurfaceSegmentIndex&) = delete;

  // segmentCrossesSurface on the indexed mesh. Not thread-safe (one scratch list).
  bool crosses(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const;

 private:
  bool crossesTriangle(Eigen::Index triangle, const Eigen::Vector3d& from,
                       const Eigen::Vector3d& to) const;

  // The VTK arrays point into these (no second copy), so they are declared first and
  // destroyed last.
  Points vertices_;
  Triangles triangles_;
  double diagonal_ = 0.0;
  vtkSmartPointer<vtkPolyData> mesh_;
  vtkSmartPointer<vtkStaticCellLocator> locator_;
  vtkSmartPointer<vtkIdList> candidates_;
};

}  // namespace tvm
