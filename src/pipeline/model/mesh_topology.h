#pragma once
// Counts of a triangle mesh's topology. Scans are often imperfect, so none of these is an
// error: `tvm info` reports them and the tracker picks its inside test from them.
#include <cstdint>

#include "pipeline/model/geometry.h"

namespace tvm {

struct MeshTopology {
  int64_t edges = 0;                // distinct undirected edges
  int64_t boundaryEdges = 0;        // edges with one incident triangle
  int64_t nonManifoldEdges = 0;     // edges with three or more incident triangles
  int64_t components = 0;           // connected components of the triangles (shared vertices)
  int64_t degenerateTriangles = 0;  // a repeated index, or zero area
  int64_t unreferencedVertices = 0;

  bool watertight() const { return boundaryEdges == 0 && nonManifoldEdges == 0; }
};

// `triangles` index `vertices` (#V × 3); indices are assumed in range (Sequence::validate).
MeshTopology analyzeTopology(const Mesh& mesh);

}  // namespace tvm
