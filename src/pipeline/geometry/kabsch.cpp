#include "pipeline/geometry/kabsch.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cassert>

namespace tvm {

Eigen::Matrix3d kabschRotation(const Eigen::Matrix3d& covariance) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance,
                                              Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d& u = svd.matrixU();
  const Eigen::Matrix3d& v = svd.matrixV();
  Eigen::Vector3d d(1.0, 1.0, (v * u.transpose()).determinant() < 0 ? -1.0 : 1.0);
  return v * d.asDiagonal() * u.transpose();
}

RigidTransform kabsch(const Points& from, const Points& to, std::span<const int> rows,
                      std::span<const float> weights) {
  assert(from.rows() == to.rows());
  const int n = rows.empty() ? static_cast<int>(from.rows()) : static_cast<int>(rows.size());
  assert(weights.empty() || static_cast<int>(weights.size()) == n);
  auto row = [&](int i) { return rows.empty() ? i : rows[i]; };
  auto weight = [&](int i) { return weights.empty() ? 1.0 : static_cast<double>(weights[i]); };

  double total = 0;
  Eigen::Vector3d meanFrom = Eigen::Vector3d::Zero(), meanTo = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    const double w = weight(i);
    total += w;
    meanFrom += w * from.row(row(i)).transpose().cast<double>();
    meanTo += w * to.row(row(i)).transpose().cast<double>();
  }
  RigidTransform result;
  if (!(total > 0)) return result;
  meanFrom /= total;
  meanTo /= total;

  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p = from.row(row(i)).transpose().cast<double>() - meanFrom;
    const Eigen::Vector3d q = to.row(row(i)).transpose().cast<double>() - meanTo;
    h += weight(i) * p * q.transpose();
  }
  const Eigen::Matrix3d r = kabschRotation(h);
  result.rotation = r.cast<float>();
  result.translation = (meanTo - r * meanFrom).cast<float>();
  return result;
}

}  // namespace tvm
