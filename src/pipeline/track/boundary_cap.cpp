#include "pipeline/track/boundary_cap.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <map>
#include <numeric>
#include <unordered_map>
#include <vector>

namespace tvm {
namespace {

// Index of the first vertex at each vertex's exact position, so meshes stored with one
// vertex copy per triangle still have shared edges.
std::vector<int32_t> weldedIndices(const Points& vertices) {
  struct Hash {
    size_t operator()(const std::array<float, 3>& p) const {
      uint32_t bits[3];
      std::memcpy(bits, p.data(), sizeof bits);
      return (static_cast<size_t>(bits[0]) * 73856093u) ^
             (static_cast<size_t>(bits[1]) * 19349663u) ^
             (static_cast<size_t>(bits[2]) * 83492791u);
    }
  };
  std::unordered_map<std::array<float, 3>, int32_t, Hash> first;
  first.reserve(static_cast<size_t>(vertices.rows()));
  std::vector<int32_t> welded(static_cast<size_t>(vertices.rows()));
  for (Eigen::Index v = 0; v < vertices.rows(); ++v) {
    // +0.0f folds −0 into 0, which compare equal but differ in bits.
    const std::array<float, 3> p{vertices(v, 0) + 0.0f, vertices(v, 1) + 0.0f,
                                 vertices(v, 2) + 0.0f};
    welded[v] = first.emplace(p, static_cast<int32_t>(v)).first->second;
  }
  return welded;
}

int32_t findRoot(std::vector<int32_t>& parent, int32_t v) {
  while (parent[v] != v)
    v = parent[v] = parent[parent[v]];
  return v;
}

}  // namespace

Mesh boundaryCap(const Mesh& mesh) {
  const std::vector<int32_t> welded = weldedIndices(mesh.vertices);
  // Net count of each undirected edge (lo, hi): +1 per a→b with a < b, −1 per the reverse.
  std::map<std::pair<int32_t, int32_t>, int> net;
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
    for (int c = 0; c < 3; ++c) {
      const int32_t a = welded[mesh.triangles(t, c)], b = welded[mesh.triangles(t, (c + 1) % 3)];
      if (a == b) continue;
      net[{std::min(a, b), std::max(a, b)}] += a < b ? 1 : -1;
    }
  struct Edge {
    int32_t a, b;  // boundary direction a→b
    int multiplicity;
  };
  std::vector<Edge> boundary;
  for (const auto& [edge, count] : net)
    if (count != 0)
      boundary.push_back(count > 0 ? Edge{edge.first, edge.second, count}
                                   : Edge{edge.second, edge.first, -count});
  Mesh cap;
  if (boundary.empty()) return cap;

  // Pieces of the boundary: each is a cycle by itself, so a cone over it closes it.
  std::vector<int32_t> parent(static_cast<size_t>(mesh.vertices.rows()));
  std::iota(parent.begin(), parent.end(), 0);
  for (const Edge& e : boundary)
    parent[findRoot(parent, e.a)] = findRoot(parent, e.b);
  std::map<int32_t, int32_t> apexOf;  // root → apex row in cap.vertices
  std::vector<Eigen::Vector3d> sums;
  std::vector<int> counts;
  std::vector<uint8_t> seen(parent.size(), 0);
  for (const Edge& e : boundary)
    for (int32_t v : {e.a, e.b}) {
      const int32_t root = findRoot(parent, v);
      const auto [it, added] = apexOf.emplace(root, static_cast<int32_t>(sums.size()));
      if (added) sums.emplace_back(Eigen::Vector3d::Zero()), counts.push_back(0);
      if (!seen[v]) {
        seen[v] = 1;
        sums[it->second] += mesh.vertices.row(v).cast<double>().transpose();
        ++counts[it->second];
      }
    }
  const Eigen::Index n = mesh.vertices.rows();
  cap.vertices.resize(n + static_cast<Eigen::Index>(sums.size()), 3);
  cap.vertices.topRows(n) = mesh.vertices;
  for (size_t p = 0; p < sums.size(); ++p)
    cap.vertices.row(n + static_cast<Eigen::Index>(p)) =
        (sums[p] / counts[p]).cast<float>().transpose();
  int rows = 0;
  for (const Edge& e : boundary)
    rows += e.multiplicity;
  cap.triangles.resize(rows, 3);
  Eigen::Index row = 0;
  for (const Edge& e : boundary) {
    const int32_t apex = static_cast<int32_t>(n) + apexOf.at(findRoot(parent, e.a));
    for (int m = 0; m < e.multiplicity; ++m)
      cap.triangles.row(row++) << apex, e.b, e.a;
  }
  return cap;
}

}  // namespace tvm
