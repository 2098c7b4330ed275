#pragma once
// One center's voxel cell in one frame drawn as translucent cubes: the voxels of the frame's
// volume nearer to that center than to any other (the tracker's cell), so a reviewer sees a
// cell that collapsed, split or reached into another limb.
#include <vtkSmartPointer.h>

#include "pipeline/model/geometry.h"
#include "pipeline/track/voxel_grid.h"

class vtkActor;
class vtkCubeSource;
class vtkPolyData;
class vtkRenderer;

namespace tvm {

// The centres (world) of the inside voxels of `grid` whose nearest center in `centers` is
// `center` (ties to the lower index, as the metrics count them). Searches a box of
// `reach` world units around the center, which a cell of a tracked sequence fits in.
Points cellVoxelCenters(const VoxelGrid& grid, const Points& centers, int center, double reach);

class CellVoxelsPresenter {
 public:
  explicit CellVoxelsPresenter(vtkRenderer* renderer);
  ~CellVoxelsPresenter();
  CellVoxelsPresenter(const CellVoxelsPresenter&) = delete;
  CellVoxelsPresenter& operator=(const CellVoxelsPresenter&) = delete;

  void setVoxels(const Points& voxelCenters, double voxelSize);
  void clear();
  void setVisible(bool visible);
  int voxelCount() const { return count_; }
  vtkActor* actor() const;

 private:
  vtkRenderer* renderer_;
  vtkSmartPointer<vtkPolyData> polyData_;
  vtkSmartPointer<vtkCubeSource> cube_;
  vtkSmartPointer<vtkActor> actor_;
  bool visible_ = true;
  int count_ = 0;
};

}  // namespace tvm
