#pragma once
// The cells of K centers over a voxel grid: every inside voxel belongs to its nearest center.
// Sums run over integer voxel coordinates in int64, so they are exact and the results do not
// depend on how the parallel loops were scheduled.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "pipeline/model/geometry.h"
#include "pipeline/track/voxel_grid.h"

namespace tvm {

using VoxelCoords = Eigen::Matrix<int32_t, Eigen::Dynamic, 3, Eigen::RowMajor>;

// A grid's inside voxels in the form the tracker works on.
struct VoxelSet {
  GridSpec spec;
  VoxelCoords coords;  // #V × 3 integer coordinates
  Points centers;      // #V × 3 voxel centres
};
VoxelSet voxelSetOf(const VoxelGrid& grid);

// Index of the nearest center of every voxel (k-d tree over the centers), in parallel.
std::vector<int32_t> assignToNearest(const Points& voxelCenters, const Points& centers);

// Nearest centers of a fixed voxel set kept up to date while the centers move a little
// between calls (Hamerly's bounds): each voxel keeps an upper bound on the distance to its
// center and a lower bound on the distance to any other; a center's move loosens them, and
// only voxels whose bounds cross are queried again. Gives the same cells as assignToNearest.
class IncrementalAssignment {
 public:
  // The voxels are referenced: they must outlive this object and not change.
  explicit IncrementalAssignment(const Points& voxelCenters);
  const std::vector<int32_t>& update(const Points& centers);
  // Voxels queried by the last update.
  int64_t lastQueried() const { return lastQueried_; }

 private:
  const Points* voxels_;
  Points previous_;
  std::vector<int32_t> cell_;
  std::vector<float> upper_, lower_;
  int64_t lastQueried_ = 0;
};

// Per cell: voxel count, mean position and second moment E[v vᵀ] (world units).
struct CellMoments {
  int64_t count = 0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
};
std::vector<CellMoments> cellMoments(const VoxelSet& voxels, const std::vector<int32_t>& cell,
                                     int cellCount, bool withSecond = true);

}  // namespace tvm
