#pragma once
// Inside test for watertight meshes with the reference tracker's arithmetic (Dvořák et al.'s
// MIT-licensed ARAP volume tracking, its CPU voxelizer), so grids agree voxel for voxel:
// - one ray along +z per (x, y) column at x = f32(origin_x + f32(f32(i · a) + f32(a / 2))),
//   the same for y, with a and the origin taken as float32;
// - a triangle is hit when the ray passes inside it or on its border: edges and offsets from
//   its first vertex in float32, barycentrics in double, a hit when none is negative, and
//   no hit for a triangle with zero area in xy. So a ray along an edge hits both triangles
//   and a ray through a vertex hits every triangle around it (a closed mesh then gives the
//   column an even count and leaves it outside, as the reference does);
// - the hit's z is the triangle's plane in float32: n = (p1 − p0) × (p2 − p0),
//   z = ((n · p0 − n_x x) − n_y y) / n_z (a NaN never counts, ±inf counts everywhere or nowhere);
// - the samples of a column are z_0 = f32(origin_z + a / 2), z_{k+1} = f32(z_k + a), and
//   voxel k is inside when an odd number of hits lie strictly below z_k.
// Bit-exact against the reference on its own per-frame grid (gridSpecForMesh) for the same
// float vertices (both read OBJ coordinates to the nearest float). On the tracker's shared
// grid (one voxel size for the sequence, the default) the same arithmetic runs on a grid the
// reference never uses; only the largest frame's grid is the reference's there. Not
// reference-exact: GridSpec::voxelCenter (double; the voxel centres the tracker samples and
// moves may differ from the reference's float32 ones in the last bit) and the
// winding-number voxelizer (the reference has none).
#include "pipeline/model/geometry.h"
#include "pipeline/track/voxel_grid.h"

namespace tvm {

// Serial; callers parallelise over frames.
VoxelGrid voxelizeByParity(const Mesh& mesh, const GridSpec& spec);

}  // namespace tvm
