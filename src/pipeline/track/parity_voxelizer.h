#pragma once
// Inside test for watertight meshes, with the reference tracker's semantics so grids agree
// voxel for voxel: one ray along +z through the voxel centres of each (x, y) column, hits
// found with an inclusive barycentric test in xy, a voxel inside when an odd number of hits
// lie strictly below its centre.
#include "pipeline/model/geometry.h"
#include "pipeline/track/voxel_grid.h"

namespace tvm {

// Serial; callers parallelise over frames.
VoxelGrid voxelizeByParity(const Mesh& mesh, const GridSpec& spec);

}  // namespace tvm
