#pragma once
// Closed test meshes with known insides for the tracking tests.
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "pipeline/model/geometry.h"

namespace tvm::test {

// Torus about the z axis (major radius R, tube radius r), outward-facing, then rotated by a
// generic rotation so no edge or vertex lines up with the voxel columns.
inline Mesh torusMesh(double R, double r, int nu, int nv, bool tilt = true) {
  Mesh mesh;
  mesh.vertices.resize(static_cast<Eigen::Index>(nu) * nv, 3);
  const Eigen::Matrix3d rotation =
      tilt ? Eigen::Matrix3d(Eigen::AngleAxisd(0.37, Eigen::Vector3d(1, 2, 3).normalized()))
           : Eigen::Matrix3d::Identity();
  for (int u = 0; u < nu; ++u)
    for (int v = 0; v < nv; ++v) {
      const double a = 2 * std::numbers::pi * u / nu, b = 2 * std::numbers::pi * v / nv;
      const Eigen::Vector3d p((R + r * std::cos(b)) * std::cos(a),
                              (R + r * std::cos(b)) * std::sin(a), r * std::sin(b));
      mesh.vertices.row(u * nv + v) = (rotation * p).cast<float>().transpose();
    }
  mesh.triangles.resize(2 * static_cast<Eigen::Index>(nu) * nv, 3);
  Eigen::Index t = 0;
  for (int u = 0; u < nu; ++u)
    for (int v = 0; v < nv; ++v) {
      const int a = u * nv + v, b = ((u + 1) % nu) * nv + v, c = ((u + 1) % nu) * nv + (v + 1) % nv,
                d = u * nv + (v + 1) % nv;
      mesh.triangles.row(t++) << a, b, c;
      mesh.triangles.row(t++) << a, c, d;
    }
  return mesh;
}

// The same mesh without every `stride`-th triangle: holes, so not watertight.
inline Mesh withHoles(const Mesh& mesh, int stride) {
  Mesh out;
  out.vertices = mesh.vertices;
  out.triangles.resize(mesh.triangles.rows() - (mesh.triangles.rows() + stride - 1) / stride, 3);
  Eigen::Index row = 0;
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
    if (t % stride != 0) out.triangles.row(row++) = mesh.triangles.row(t);
  out.triangles.conservativeResize(row, 3);
  return out;
}

}  // namespace tvm::test
