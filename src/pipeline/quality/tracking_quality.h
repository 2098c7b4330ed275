#pragma once
// Tracking-quality measures for QA (issue #5 step 5): how evenly the centers split each
// frame's volume (DFU, the relative deviation of their cells' voxel counts) and how many
// centers sit outside it.
#include <cstdint>
#include <vector>

#include "pipeline/model/geometry.h"
#include "pipeline/model/progress.h"
#include "pipeline/model/sequence.h"
#include "pipeline/track/voxel_grid.h"
#include "pipeline/track/voxelizer.h"

namespace tvm {

// Voxels of each center's cell (inside voxels assigned to their nearest center).
std::vector<int64_t> cellVoxelCounts(const VoxelGrid& grid, const Points& centers);
// std / mean of the counts (population std); 0 for no cells or no voxels.
double dfu(const std::vector<int64_t>& counts);
// Indices of centers whose voxel is not inside (or that lie off the grid).
std::vector<int> centersOutside(const VoxelGrid& grid, const Points& centers);

struct FrameQuality {
  double dfu = 0;
  int outside = 0;
  int64_t voxels = 0;
  int64_t emptyCells = 0;
};

struct SequenceQuality {
  std::vector<FrameQuality> frames;
  double meanDfu = 0, maxDfu = 0;
  int maxOutside = 0;
  int64_t totalOutside = 0;
};

// Summary of per-frame figures.
SequenceQuality summarize(std::vector<FrameQuality> frames);

// Measures a tracked sequence on given voxels (one grid per frame). Throws Error when the
// sequence has no centers or the grid count differs from the frame count.
SequenceQuality measureQuality(const Sequence& sequence, const std::vector<VoxelGrid>& grids);
// Voxelizes (in parallel) and measures. Throws Cancelled when `progress` returns false.
SequenceQuality measureQuality(const Sequence& sequence, const VoxelizerOptions& options,
                               const Progress& progress = {});

}  // namespace tvm
