#include "synth/scan_defects.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

#include "synth/scan_artifacts.h"

namespace tvm::synth {

namespace {

Eigen::Vector3f centroid(const Mesh& m, Eigen::Index t) {
  return (m.vertices.row(m.triangles(t, 0)) + m.vertices.row(m.triangles(t, 1)) +
          m.vertices.row(m.triangles(t, 2)))
             .transpose() /
         3.f;
}

Eigen::Vector3f unitNormal(const Mesh& m, Eigen::Index t) {
  const Eigen::Vector3f a = m.vertices.row(m.triangles(t, 0)).transpose();
  const Eigen::Vector3f b = m.vertices.row(m.triangles(t, 1)).transpose();
  const Eigen::Vector3f c = m.vertices.row(m.triangles(t, 2)).transpose();
  return (b - a).cross(c - a).normalized();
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

// The cap: above a horizontal plane `depth` below the top of the head, near the head.
void cutHeadCap(const Mesh& m, const GroundTruth& scene, int frame, float depth,
                std::vector<char>& keepTriangle) {
  const Humanoid& body = scene.body();
  const int head = body.skeleton().require("head");
  const RigidTransform& t = scene.pose(frame)[head];
  for (const Primitive& p : body.primitives()) {
    if (p.bone != head || p.kind != Primitive::Kind::Ellipsoid) continue;
    const Eigen::Vector3f center = apply(t, p.center);
    // Support of the ellipsoid R·diag(r) in +y.
    const float top = center.y() + t.rotation.row(1).transpose().cwiseProduct(p.radii).norm();
    const float reach = 1.2f * p.radii.maxCoeff();
    for (Eigen::Index i = 0; i < m.triangles.rows(); ++i) {
      const Eigen::Vector3f c = centroid(m, i);
      if (c.y() > top - depth && (c - center).norm() < reach) keepTriangle[i] = 0;
    }
  }
}

// Surface a camera cannot see: another part (or the ball) lies close in front of it.
void cutOccluded(const Mesh& m, const GroundTruth& scene, int frame, float reach,
                 std::vector<char>& keepTriangle) {
  for (Eigen::Index t = 0; t < m.triangles.rows(); ++t) {
    if (!keepTriangle[t]) continue;
    const Eigen::Vector3f c = centroid(m, t), n = unitNormal(m, t);
    for (float s : {0.25f, 0.5f, 0.75f, 1.f})
      if (scene.signedDistance(frame, c + (s * reach) * n) < 0.5f * s * reach) {
        keepTriangle[t] = 0;
        break;
      }
  }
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

void applyScanDefects(Mesh& mesh, const ScanDefects& defects, const GroundTruth& scene, int frame,
                      float spacing, uint64_t seed) {
  Random random(mixSeed(seed));
  std::vector<char> keepTriangle(mesh.triangles.rows(), 1);
  if (defects.openFloor)
    for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
      if (centroid(mesh, t).y() < defects.floorHeight) keepTriangle[t] = 0;
  if (defects.headCap > 0) cutHeadCap(mesh, scene, frame, defects.headCap, keepTriangle);
  if (defects.occlusion > 0) cutOccluded(mesh, scene, frame, defects.occlusion, keepTriangle);
  if (defects.holes > 0) punchHoles(mesh, defects.holes, defects.holeRadius, random, keepTriangle);
  if (std::find(keepTriangle.begin(), keepTriangle.end(), 0) != keepTriangle.end())
    keep(mesh, keepTriangle);
  if (defects.noise > 0) addNoise(mesh, defects.noise, random);
  // Added last, so noise does not lift a degenerate triangle off zero area.
  if (defects.debris > 0) addDebris(mesh, defects.debris, scene, frame, spacing, random);
  if (defects.nonManifoldEdges > 0) addNonManifoldEdges(mesh, defects.nonManifoldEdges, random);
  if (defects.degenerateTriangles > 0)
    addDegenerateTriangles(mesh, defects.degenerateTriangles, random);
}

}  // namespace tvm::synth
