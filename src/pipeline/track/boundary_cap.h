#pragma once
// The boundary of a triangle mesh as a chain (every edge with its net directed count: a→b
// minus b→a over all triangles, after welding equal positions), and a cap over it: for each
// connected piece of the boundary, the cone from its centroid. The mesh plus its cap is a
// closed surface, so w_mesh = w_closed − w_cap, where w_closed is an integer that a signed ray
// count gives exactly and w_cap is small away from the holes: the winding-number voxelizer
// evaluates only w_cap, and only near the caps.
#include "pipeline/model/geometry.h"

namespace tvm {

// Triangles (apex, b, a) for every boundary edge a→b, repeated by the edge's multiplicity,
// over the mesh's (welded) vertices plus one apex per boundary piece. Empty for a closed,
// consistently oriented mesh.
Mesh boundaryCap(const Mesh& mesh);

}  // namespace tvm
