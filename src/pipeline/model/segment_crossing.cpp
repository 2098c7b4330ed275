#include "pipeline/model/segment_crossing.h"

#include <Eigen/Geometry>
#include <cmath>

namespace tvm {

bool segmentCrossesTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                            const Eigen::Vector3d& c, const Eigen::Vector3d& from,
                            const Eigen::Vector3d& to) {
  // Möller–Trumbore on the segment's parameter t in (0, 1); a center on the surface itself
  // (t ≈ 1) is not hidden by it.
  constexpr double kEnd = 1.0 - 1e-6;
  const Eigen::Vector3d direction = to - from;
  const Eigen::Vector3d ab = b - a, ac = c - a;
  const Eigen::Vector3d p = direction.cross(ac);
  const double det = ab.dot(p);
  if (std::abs(det) < 1e-300) return false;  // parallel to the triangle
  const Eigen::Vector3d s = from - a;
  const double u = s.dot(p) / det;
  if (u < 0.0 || u > 1.0) return false;
  const Eigen::Vector3d q = s.cross(ab);
  const double v = direction.dot(q) / det;
  if (v < 0.0 || u + v > 1.0) return false;
  const double t = ac.dot(q) / det;
  return t > 0.0 && t < kEnd;
}

namespace {

Eigen::Vector3d corner(const Points& vertices, const Triangles& triangles, Eigen::Index f, int k) {
  return vertices.row(triangles(f, k)).transpose().cast<double>();
}

}  // namespace

bool segmentCrossesTriangle(const Points& vertices, const Triangles& triangles,
                            Eigen::Index triangle, const Eigen::Vector3d& from,
                            const Eigen::Vector3d& to) {
  return segmentCrossesTriangle(corner(vertices, triangles, triangle, 0),
                                corner(vertices, triangles, triangle, 1),
                                corner(vertices, triangles, triangle, 2), from, to);
}

bool segmentCrossesSurface(const Points& vertices, const Triangles& triangles,
                           const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
    if (segmentCrossesTriangle(vertices, triangles, f, from, to)) return true;
  return false;
}

}  // namespace tvm
