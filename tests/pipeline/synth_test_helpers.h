#pragma once
// Brute-force counts of a generated frame's topology, independent of
// pipeline/model/mesh_topology (which `tvm info` uses), and file helpers for the synth tests.
#include <Eigen/Geometry>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "pipeline/model/geometry.h"

namespace tvm::synth::helpers {

struct Topology {
  int components = 0;  // of the triangles, sharing vertices
  long euler = 0;      // χ = V − E + F over the used vertices
  long boundaryEdges = 0;
  long nonManifoldEdges = 0;
  long degenerateTriangles = 0;  // a repeated index or exactly zero area (in double)
};

inline int findRoot(std::vector<int>& parent, int x) {
  while (parent[x] != x)
    x = parent[x] = parent[parent[x]];
  return x;
}

// Root of each vertex's component (by union–find over the triangles' edges).
inline std::vector<int> componentOf(const Mesh& m) {
  std::vector<int> parent(m.vertices.rows());
  std::iota(parent.begin(), parent.end(), 0);
  for (Eigen::Index t = 0; t < m.triangles.rows(); ++t)
    for (int c = 0; c < 3; ++c)
      parent[findRoot(parent, m.triangles(t, c))] = findRoot(parent, m.triangles(t, (c + 1) % 3));
  for (int v = 0; v < int(parent.size()); ++v)
    parent[v] = findRoot(parent, v);
  return parent;
}

inline Topology topology(const Mesh& m) {
  std::map<std::pair<int, int>, int> edges;
  Topology out;
  for (Eigen::Index t = 0; t < m.triangles.rows(); ++t) {
    const int a = m.triangles(t, 0), b = m.triangles(t, 1), c = m.triangles(t, 2);
    const Eigen::Vector3d pa = m.vertices.row(a).cast<double>().transpose();
    const Eigen::Vector3d pb = m.vertices.row(b).cast<double>().transpose();
    const Eigen::Vector3d pc = m.vertices.row(c).cast<double>().transpose();
    out.degenerateTriangles += a == b || b == c || a == c || (pb - pa).cross(pc - pa).norm() == 0;
    for (int k = 0; k < 3; ++k) {
      const int u = m.triangles(t, k), v = m.triangles(t, (k + 1) % 3);
      if (u != v) ++edges[{std::min(u, v), std::max(u, v)}];
    }
  }
  const std::vector<int> root = componentOf(m);
  std::set<int> used, roots;
  for (Eigen::Index t = 0; t < m.triangles.rows(); ++t)
    for (int c = 0; c < 3; ++c)
      used.insert(m.triangles(t, c));
  for (int v : used)
    roots.insert(root[v]);
  out.components = int(roots.size());
  out.euler = long(used.size()) - long(edges.size()) + long(m.triangles.rows());
  for (const auto& [edge, count] : edges) {
    out.boundaryEdges += count == 1;
    out.nonManifoldEdges += count > 2;
  }
  return out;
}

inline std::string bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::map<std::string, std::string> folderBytes(const std::filesystem::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root))
    if (entry.is_regular_file())
      files[std::filesystem::relative(entry.path(), root).string()] = bytes(entry.path());
  return files;
}

}  // namespace tvm::synth::helpers
