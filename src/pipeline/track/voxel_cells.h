#pragma once
// The cells of K centers over a voxel grid: every inside voxel belongs to its nearest center.
// Sums run over integer voxel coordinates in int64, so they are exact and the results do not
// depend on how the parallel loops were scheduled.
#include <Eigen/Core>
#include <array>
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
  // Empty for a grid's own voxels. In a coarsened set (coarse_voxels.h) voxel v stands for
  // weight[v] voxels of the grid `spec` describes: `centers` holds their mean and `coords`
  // the sum of their integer coordinates, so cell counts and means come out as the grid's.
  std::vector<int32_t> weight;
};
VoxelSet voxelSetOf(const VoxelGrid& grid);

// Index of the nearest center of every voxel (k-d tree over the centers), in parallel.
std::vector<int32_t> assignToNearest(const Points& voxelCenters, const Points& centers);

// Per cell: voxel count, mean position and second moment E[v vᵀ] (world units).
struct CellMoments {
  int64_t count = 0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
};

// Nearest centers of a fixed voxel set kept up to date while the centers move a little
// between calls. Each voxel keeps Hamerly's bounds (an upper bound on the distance to its
// center, a lower bound on the distance to any other); a center's move loosens them, and only
// voxels whose bounds cross are looked at again. Those are checked against their center's
// nearest neighbours only (any center nearer to voxel v than its center c lies within
// 2·|v − c| of c), so the k-d tree is needed only when that list is too short. The cells'
// voxel counts and integer coordinate sums follow the voxels that change cell.
// The nearest center is the one of smallest (squared float distance, index), so cells are the
// same as assignToNearest's up to ties and do not depend on thread scheduling. A weighted set's
// voxels count with their weights.
class IncrementalAssignment {
 public:
  // The voxels are referenced: they must outlive this object and not change.
  explicit IncrementalAssignment(const VoxelSet& voxels);
  const std::vector<int32_t>& update(const Points& centers);
  static constexpr int kRun = 16;  // voxels per run
  // Voxels whose nearest center was searched for in the last update.
  int64_t lastQueried() const { return lastQueried_; }
  // Count and mean of every cell after the last update (no second moments), exactly as
  // cellMoments(voxels, cells, K, false) gives them.
  std::vector<CellMoments> cellMeans() const;

 private:
  const VoxelSet* voxels_;
  Points previous_;
  std::vector<int32_t> cell_;
  std::vector<float> upper_, lower_;
  std::vector<std::array<int64_t, 4>> sums_;  // per cell: count, Σ i, Σ j, Σ k
  // Runs of consecutive voxels that all belong to one cell keep one pair of bounds for the
  // run, so the voxels inside a cell are skipped a run at a time (cell < 0: checked per
  // voxel). The voxels' own bounds are brought up to date from `moved` and `maxMoved` (the
  // run's center's and the largest moves summed since) when the run is looked into.
  struct Run {
    int32_t cell = -1;
    float lower = 0, upper = 0;
    float moved = 0, maxMoved = 0;
  };
  std::vector<Run> runs_;
  int64_t lastQueried_ = 0;
  struct Pass;  // one update's steps (voxel_cells.cpp)
};

// Second moments need a grid's own voxels (an unweighted set).
std::vector<CellMoments> cellMoments(const VoxelSet& voxels, const std::vector<int32_t>& cell,
                                     int cellCount, bool withSecond = true);

}  // namespace tvm
