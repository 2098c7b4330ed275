#pragma once
// The voxel count of every center's cell (its inside voxels nearer to it than to any other
// center) over one frame's grid, for QA's many frames: the cells assignToNearest gives, found
// a block of 4 × 4 × 4 voxels at a time. A block's candidates are the centers that can be
// nearest to any of its voxels (nearer to the block than the nearest center's far corner;
// ~20 at 45 voxels per cell), and each voxel compares them four at a time in SSE registers:
// several times cheaper than a k-d tree query per voxel. Nearest is the least (float squared
// distance, computed as nanoflann's k-d tree does, then index), so the counts are
// assignToNearest's up to exact ties, and the same on every run.
#include <cstdint>
#include <vector>

#include "pipeline/model/geometry.h"
#include "pipeline/track/voxel_grid.h"

namespace tvm {

// counts[i] = voxels of center i's cell; all 0 when the grid has none. Serial (callers run
// frames in parallel).
std::vector<int64_t> nearestCenterCounts(const VoxelGrid& grid, const Points& centers);

}  // namespace tvm
