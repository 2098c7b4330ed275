#pragma once
// A voxel set seen at a coarser resolution, for multilevel Lloyd sampling: every block of
// f × f × f grid voxels that holds inside voxels becomes one weighted voxel standing for them
// (its weight their count, its position their mean, its coordinates their coordinates'
// sum), so cell counts and centroids over the coarse set are exactly those of the fine voxels
// the coarse cells hold, with f³ times fewer points to assign.
#include "pipeline/track/voxel_cells.h"

namespace tvm {

// `fine` must be a grid's own set (no weights). The result's order (blocks by slab, then by
// the other two block coordinates) does not depend on the order of `fine`'s voxels or on the
// thread count. factor 1 returns a copy.
VoxelSet coarsenVoxels(const VoxelSet& fine, int factor);

}  // namespace tvm
