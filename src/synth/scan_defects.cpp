#include "synth/scan_defects.h"

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

namespace tvm::synth {

uint64_t mixSeed(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

namespace {

// Portable random numbers: the standard distributions differ between library vendors.
class Random {
 public:
  explicit Random(uint64_t seed) : state_(seed) {}
  uint64_t next() { return mixSeed(state_++); }
  double uniform() { return double(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double normal() {                                              // Box–Muller
    const double u = 1.0 - uniform(), v = uniform();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(6.283185307179586 * v);
  }

 private:
  uint64_t state_;
};

Eigen::Vector3f centroid(const Mesh& m, Eigen::Index t) {
  return (m.vertices.row(m.triangles(t, 0)) + m.vertices.row(m.triangles(t, 1)) +
          m.vertices.row(m.triangles(t, 2)))
             .transpose() /
         3.f;
}

// Keeps the triangles flagged true and the vertices they use, in their original order.
void keep(Mesh& m, const std::vector<char>& keepTriangle) {
  std::vector<int32_t> remap(m.vertices.rows(), -1);
  Eigen::Index nt = 0;
  for (Eigen::Index t = 0; t < m.triangles.rows(); ++t)
    if (keepTriangle[t]) {
      for (int c = 0; c < 3; ++c)
        remap[m.triangles(t, c)] = 0;
      m.triangles.row(nt++) = m.triangles.row(t);
    }
  m.triangles.conservativeResize(nt, 3);
  int32_t nv = 0;
  for (Eigen::Index v = 0; v < m.vertices.rows(); ++v)
    if (remap[v] == 0) {
      m.vertices.row(nv) = m.vertices.row(v);
      remap[v] = nv++;
    }
  m.vertices.conservativeResize(nv, 3);
  for (Eigen::Index t = 0; t < nt; ++t)
    for (int c = 0; c < 3; ++c)
      m.triangles(t, c) = remap[m.triangles(t, c)];
}

void punchHoles(const Mesh& m, int holes, float radius, Random& random,
                std::vector<char>& keepTriangle) {
  const Eigen::Index nt = m.triangles.rows();
  // Triangles around each vertex, for growing a patch across shared vertices.
  std::vector<std::vector<int32_t>> around(m.vertices.rows());
  for (Eigen::Index t = 0; t < nt; ++t)
    for (int c = 0; c < 3; ++c)
      around[m.triangles(t, c)].push_back(int32_t(t));
  for (int h = 0; h < holes && nt > 0; ++h) {
    const Eigen::Index seed = Eigen::Index(random.next() % uint64_t(nt));
    const Eigen::Vector3f center = centroid(m, seed);
    std::vector<int32_t> stack{int32_t(seed)};
    std::vector<char> seen(nt, 0);
    seen[seed] = 1;
    while (!stack.empty()) {
      const int32_t t = stack.back();
      stack.pop_back();
      keepTriangle[t] = 0;
      for (int c = 0; c < 3; ++c)
        for (int32_t u : around[m.triangles(t, c)])
          if (!seen[u] && (centroid(m, u) - center).norm() < radius) {
            seen[u] = 1;
            stack.push_back(u);
          }
    }
  }
}

void addNoise(Mesh& m, float sigma, Random& random) {
  // Area-weighted vertex normals.
  Points normals = Points::Zero(m.vertices.rows(), 3);
  for (Eigen::Index t = 0; t < m.triangles.rows(); ++t) {
    const Eigen::RowVector3f a = m.vertices.row(m.triangles(t, 0));
    const Eigen::RowVector3f n =
        (m.vertices.row(m.triangles(t, 1)) - a).cross(m.vertices.row(m.triangles(t, 2)) - a);
    for (int c = 0; c < 3; ++c)
      normals.row(m.triangles(t, c)) += n;
  }
  for (Eigen::Index v = 0; v < m.vertices.rows(); ++v) {
    const float len = normals.row(v).norm();
    const float offset = float(random.normal()) * sigma;
    if (len > 0) m.vertices.row(v) += normals.row(v) * (offset / len);
  }
}

}  // namespace

void applyScanDefects(Mesh& mesh, const ScanDefects& defects, uint64_t seed) {
  Random random(mixSeed(seed));
  std::vector<char> keepTriangle(mesh.triangles.rows(), 1);
  if (defects.openFloor)
    for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
      if (centroid(mesh, t).y() < defects.floorHeight) keepTriangle[t] = 0;
  if (defects.holes > 0) punchHoles(mesh, defects.holes, defects.holeRadius, random, keepTriangle);
  if (defects.openFloor || defects.holes > 0) keep(mesh, keepTriangle);
  if (defects.noise > 0) addNoise(mesh, defects.noise, random);
}

}  // namespace tvm::synth
