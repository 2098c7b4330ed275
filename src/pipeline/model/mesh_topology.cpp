#include "pipeline/model/mesh_topology.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <numeric>
#include <vector>

namespace tvm {

namespace {

// Union-find with path halving; small and enough for one mesh.
class DisjointSets {
 public:
  explicit DisjointSets(size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  int32_t find(int32_t x) {
    while (parent_[x] != x)
      x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void unite(int32_t a, int32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<int32_t> parent_;
};

uint64_t edgeKey(int32_t a, int32_t b) {
  const auto lo = static_cast<uint64_t>(std::min(a, b));
  const auto hi = static_cast<uint64_t>(std::max(a, b));
  return (lo << 32) | hi;
}

}  // namespace

MeshTopology analyzeTopology(const Mesh& mesh) {
  MeshTopology topology;
  const auto& tris = mesh.triangles;
  const auto& verts = mesh.vertices;

  // Zero area relative to the mesh's scale: float noise on a 1-unit mesh is ~1e-7.
  const float extent =
      verts.rows() > 0 ? (verts.colwise().maxCoeff() - verts.colwise().minCoeff()).norm() : 0.0f;
  const float areaEpsilon = 1e-12f * extent * extent;

  std::vector<uint64_t> edges;
  edges.reserve(static_cast<size_t>(tris.rows()) * 3);
  std::vector<char> referenced(static_cast<size_t>(verts.rows()), 0);
  DisjointSets sets(static_cast<size_t>(verts.rows()));

  for (Eigen::Index t = 0; t < tris.rows(); ++t) {
    const int32_t a = tris(t, 0), b = tris(t, 1), c = tris(t, 2);
    referenced[a] = referenced[b] = referenced[c] = 1;
    sets.unite(a, b);
    sets.unite(a, c);
    const bool repeated = a == b || b == c || a == c;
    const Eigen::Vector3f ab = verts.row(b) - verts.row(a);
    const Eigen::Vector3f ac = verts.row(c) - verts.row(a);
    if (repeated || 0.5f * ab.cross(ac).norm() <= areaEpsilon) ++topology.degenerateTriangles;
    if (a != b) edges.push_back(edgeKey(a, b));
    if (b != c) edges.push_back(edgeKey(b, c));
    if (c != a) edges.push_back(edgeKey(c, a));
  }

  std::sort(edges.begin(), edges.end());
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j] == edges[i])
      ++j;
    const size_t incident = j - i;
    ++topology.edges;
    if (incident == 1) ++topology.boundaryEdges;
    if (incident > 2) ++topology.nonManifoldEdges;
    i = j;
  }

  for (int32_t v = 0; v < static_cast<int32_t>(verts.rows()); ++v) {
    if (!referenced[v])
      ++topology.unreferencedVertices;
    else if (sets.find(v) == v)
      ++topology.components;
  }
  return topology;
}

}  // namespace tvm
