#include "synth/scan_artifacts.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace tvm::synth {

namespace {

uint64_t edgeKey(int32_t a, int32_t b) {
  return (uint64_t(uint32_t(std::min(a, b))) << 32) | uint32_t(std::max(a, b));
}

// The triangles on each undirected edge.
std::unordered_map<uint64_t, std::vector<int32_t>> edgeTriangles(const Triangles& triangles) {
  std::unordered_map<uint64_t, std::vector<int32_t>> out;
  out.reserve(size_t(triangles.rows()) * 2);
  for (Eigen::Index t = 0; t < triangles.rows(); ++t)
    for (int c = 0; c < 3; ++c)
      out[edgeKey(triangles(t, c), triangles(t, (c + 1) % 3))].push_back(int32_t(t));
  return out;
}

void append(Mesh& m, const Points& vertices, const Triangles& triangles) {
  const auto base = static_cast<int32_t>(m.vertices.rows());
  const Eigen::Index nv = m.vertices.rows(), nt = m.triangles.rows();
  m.vertices.conservativeResize(nv + vertices.rows(), 3);
  m.vertices.bottomRows(vertices.rows()) = vertices;
  m.triangles.conservativeResize(nt + triangles.rows(), 3);
  m.triangles.bottomRows(triangles.rows()) = triangles.array() + base;
}

// A unit icosahedron, triangles oriented outwards.
void icosahedron(Points& v, Triangles& t) {
  const float p = 0.5f * (1.f + std::sqrt(5.f));
  v.resize(12, 3);
  v << -1, p, 0, 1, p, 0, -1, -p, 0, 1, -p, 0, 0, -1, p, 0, 1, p, 0, -1, -p, 0, 1, -p, p, 0, -1, p,
      0, 1, -p, 0, -1, -p, 0, 1;
  v.rowwise().normalize();
  t.resize(20, 3);
  t << 0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6, 7,
      1, 8, 3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8,
      1;
}

// A random point near the scene, at least `clearance` from it (within a few hundred tries).
Eigen::Vector3f freeSpot(const GroundTruth& scene, int frame, float clearance, Random& random) {
  Eigen::Vector3f lo, hi;
  scene.bounds(frame, lo, hi);
  lo.array() -= 0.25f;
  hi.array() += 0.25f;
  lo.y() = std::max(lo.y(), clearance);  // above the floor, which a scan has removed
  Eigen::Vector3f p = lo;
  for (int attempt = 0; attempt < 400; ++attempt) {
    for (int k = 0; k < 3; ++k)
      p[k] = float(random.uniform(lo[k], hi[k]));
    if (scene.signedDistance(frame, p) > clearance) break;
  }
  return p;
}

}  // namespace

void addDebris(Mesh& mesh, int count, const GroundTruth& scene, int frame, float spacing,
               Random& random) {
  Points unit;
  Triangles faces;
  icosahedron(unit, faces);
  for (int d = 0; d < count; ++d) {
    const float radius = spacing * float(random.uniform(0.5, 1.0));
    const Eigen::Vector3f at = freeSpot(scene, frame, radius + 3.f * spacing, random);
    Points v(12, 3);
    for (int i = 0; i < 12; ++i)
      v.row(i) = at.transpose() + unit.row(i) * (radius * float(random.uniform(0.75, 1.25)));
    if (d % 2 == 0) {
      append(mesh, v, faces);
      continue;
    }
    // Open: without vertex 0 and the five triangles around it (rows 0–4 of `faces`).
    Triangles open = faces.bottomRows(15).array() - 1;
    append(mesh, v.bottomRows(11), open);
  }
}

void addNonManifoldEdges(Mesh& mesh, int count, Random& random) {
  const auto edges = edgeTriangles(mesh.triangles);
  std::unordered_set<uint64_t> used;
  const Eigen::Index nt = mesh.triangles.rows();
  for (int attempt = 0; int(used.size()) < count && nt > 0 && attempt < 1000 * count; ++attempt) {
    const Eigen::Index t = random.index(nt);
    const int c = int(random.index(3));
    const int32_t a = mesh.triangles(t, c), b = mesh.triangles(t, (c + 1) % 3);
    const uint64_t key = edgeKey(a, b);
    if (edges.at(key).size() != 2 || used.count(key)) continue;
    used.insert(key);
    // The flap's tip stands half the edge's length out along the surface normal.
    const Eigen::Vector3f pa = mesh.vertices.row(a).transpose(),
                          pb = mesh.vertices.row(b).transpose();
    const Eigen::Vector3f pc = mesh.vertices.row(mesh.triangles(t, (c + 2) % 3)).transpose();
    const Eigen::Vector3f n = (pb - pa).cross(pc - pa).normalized();
    const auto x = static_cast<int32_t>(mesh.vertices.rows());
    mesh.vertices.conservativeResize(x + 1, 3);
    mesh.vertices.row(x) = (0.5f * (pa + pb) + 0.5f * (pb - pa).norm() * n).transpose();
    const Eigen::Index rows = mesh.triangles.rows();
    mesh.triangles.conservativeResize(rows + 2, 3);
    mesh.triangles.row(rows) << a, b, x;
    mesh.triangles.row(rows + 1) << b, a, x;
  }
}

void addDegenerateTriangles(Mesh& mesh, int count, Random& random) {
  const auto edges = edgeTriangles(mesh.triangles);
  const Eigen::Index nt = mesh.triangles.rows();
  std::vector<char> touched(nt, 0);
  // Splitting an edge of a triangle on a non-manifold edge (a flap) would give it company.
  for (const auto& [key, beside] : edges)
    if (beside.size() > 2)
      for (int32_t u : beside)
        touched[u] = 1;
  int made = 0;
  for (int attempt = 0; made < count && nt > 0 && attempt < 1000 * count; ++attempt) {
    const Eigen::Index t = random.index(nt);
    const int c = int(random.index(3));
    if (touched[t]) continue;  // its row no longer holds the edges `edges` lists
    const int32_t p = mesh.triangles(t, c), q = mesh.triangles(t, (c + 1) % 3);
    const std::vector<int32_t>& beside = edges.at(edgeKey(p, q));
    // Inner edges give two, boundary edges one; non-manifold ones are left alone.
    const int gives = beside.size() == 2 ? 2 : beside.size() == 1 ? 1 : 0;
    if (gives == 0 || made + gives > count) continue;
    if (std::any_of(beside.begin(), beside.end(), [&](int32_t u) { return touched[u]; })) continue;
    const auto m = static_cast<int32_t>(mesh.vertices.rows());
    mesh.vertices.conservativeResize(m + 1, 3);
    mesh.vertices.row(m) = mesh.vertices.row(p);
    for (int32_t u : beside) {
      touched[u] = 1;
      // (i, j, k) with the edge as i→j becomes (i, m, k) and (m, j, k); the one of them
      // with p and m is the sliver.
      int i = 0;
      while (!((mesh.triangles(u, i) == p || mesh.triangles(u, i) == q) &&
               (mesh.triangles(u, (i + 1) % 3) == p || mesh.triangles(u, (i + 1) % 3) == q)))
        ++i;
      const int32_t vi = mesh.triangles(u, i), vj = mesh.triangles(u, (i + 1) % 3),
                    vk = mesh.triangles(u, (i + 2) % 3);
      mesh.triangles.row(u) << vi, m, vk;
      const Eigen::Index rows = mesh.triangles.rows();
      mesh.triangles.conservativeResize(rows + 1, 3);
      mesh.triangles.row(rows) << m, vj, vk;
    }
    made += gives;
  }
}

}  // namespace tvm::synth
