#pragma once
// A scan's debris — small floating blobs of noise, different in every frame — becomes inside
// voxels like the body. A center sampled into a blob loses it in the next frame, has no data
// and no neighbours, and the extrapolated guess carries it off at constant speed; cells
// beside a blob reach out for it. So tracking drops the 6-connected components of inside
// voxels that are too small to hold a cell (a prop or a limb split off by a contact is
// hundreds of cells).
#include <cstdint>

#include "pipeline/track/voxel_cells.h"

namespace tvm {

// The voxels of the grid's own set (no weights) in components of at least `minVoxels`,
// in the same order. Components are found over the z runs of each column, so the cost is
// that of one pass over the voxels.
// Taken by value: when nothing is dropped (the usual case) the set is handed back, not copied.
VoxelSet withoutSmallComponents(VoxelSet voxels, int64_t minVoxels);

// Sizes of the 6-connected components, one entry per voxel of the set: the size of its
// component (the brute force for tests is a flood fill).
std::vector<int64_t> componentSizes(const VoxelSet& voxels);

}  // namespace tvm
