#pragma once
// Inside test by generalized winding number w > ½ (issue #5 step 1) for meshes with holes,
// boundaries or several components, without evaluating w at every voxel: with C the cap of
// the mesh's boundary (boundary_cap.h), mesh ∪ C is closed, so
//   w_mesh(q) = ν(q) − w_C(q),
// where ν is the signed count of crossings of mesh ∪ C below q along z (exact, one pass over
// the columns as in parity ray casting) and w_C is the cap's winding number, evaluated with
// the fast winding number only where needed: blocks of voxels whose w_C range, bounded from
// the cap's distance, cannot reach a voxel's threshold ν − ½ are decided at once; the others
// are split down to single voxels. A closed mesh has no cap: then w = ν exactly.
#include "pipeline/model/geometry.h"
#include "pipeline/track/voxel_grid.h"

namespace tvm {

struct WindingVoxelizerStats {
  int64_t capTriangles = 0;
  int64_t capEvaluations = 0;  // fast winding number queries on the cap
};

// Parallel over column tiles. `beta` is the fast winding number's accuracy (β).
VoxelGrid voxelizeByWindingNumber(const Mesh& mesh, const GridSpec& spec, double beta = 2.0,
                                  WindingVoxelizerStats* stats = nullptr);

// The direct form: the fast winding number of the whole mesh at every voxel centre. The
// in-process baseline of the benchmark and the reference of the tests; ~#voxels queries.
VoxelGrid voxelizeByWindingNumberPerVoxel(const Mesh& mesh, const GridSpec& spec,
                                          double beta = 2.0);

}  // namespace tvm
