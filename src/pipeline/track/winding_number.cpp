#include "pipeline/track/winding_number.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace tvm {

double solidAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                  const Eigen::Vector3d& q) {
  const Eigen::Vector3d x = a - q, y = b - q, z = c - q;
  const double lx = x.norm(), ly = y.norm(), lz = z.norm();
  const double numerator = x.dot(y.cross(z));
  const double denominator = lx * ly * lz + x.dot(y) * lz + y.dot(z) * lx + z.dot(x) * ly;
  return 2.0 * std::atan2(numerator, denominator);
}

double windingNumber(const Mesh& mesh, const Eigen::Vector3d& q) {
  double sum = 0.0;
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
    sum += solidAngle(mesh.vertices.row(mesh.triangles(t, 0)).cast<double>().transpose(),
                      mesh.vertices.row(mesh.triangles(t, 1)).cast<double>().transpose(),
                      mesh.vertices.row(mesh.triangles(t, 2)).cast<double>().transpose(), q);
  return sum / (4.0 * std::numbers::pi);
}

}  // namespace tvm
