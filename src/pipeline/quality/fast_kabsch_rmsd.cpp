#include "pipeline/quality/fast_kabsch_rmsd.h"

#include <Eigen/LU>
#include <cmath>

namespace tvm {

double fastKabschRmsd(const Points& from, const Points& to, std::span<const int> rows) {
  if (rows.empty()) return 0.0;
  const double n = static_cast<double>(rows.size());
  Eigen::Vector3d ma = Eigen::Vector3d::Zero(), mb = Eigen::Vector3d::Zero();
  for (int j : rows) {
    ma += from.row(j).cast<double>().transpose();
    mb += to.row(j).cast<double>().transpose();
  }
  ma /= n;
  mb /= n;
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();  // Σ a bᵀ of the centred points
  double e0 = 0;
  for (int j : rows) {
    const Eigen::Vector3d a = from.row(j).cast<double>().transpose() - ma;
    const Eigen::Vector3d b = to.row(j).cast<double>().transpose() - mb;
    S.noalias() += a * b.transpose();
    e0 += a.squaredNorm() + b.squaredNorm();
  }
  e0 *= 0.5;
  const double xx = S(0, 0), xy = S(0, 1), xz = S(0, 2), yx = S(1, 0), yy = S(1, 1), yz = S(1, 2),
               zx = S(2, 0), zy = S(2, 1), zz = S(2, 2);
  Eigen::Matrix4d K;
  K << xx + yy + zz, yz - zy, zx - xz, xy - yx,  //
      yz - zy, xx - yy - zz, xy + yx, zx + xz,   //
      zx - xz, xy + yx, -xx + yy - zz, yz + zy,  //
      xy - yx, zx + xz, yz + zy, -xx - yy + zz;
  // K is traceless: det(λ − K) = λ⁴ + c2 λ² + c1 λ + c0.
  const double c2 = -2.0 * S.squaredNorm();
  const double c1 = -8.0 * S.determinant();
  const double c0 = K.determinant();
  // e0 ≥ the largest eigenvalue, and the quartic is convex beyond it: Newton descends
  // monotonically onto the largest root.
  double lambda = e0;
  for (int i = 0; i < 60; ++i) {
    const double l2 = lambda * lambda;
    const double p = (l2 + c2) * l2 + c1 * lambda + c0;
    const double dp = 4.0 * l2 * lambda + 2.0 * c2 * lambda + c1;
    if (dp <= 0) break;
    const double step = p / dp;
    lambda -= step;
    if (std::abs(step) <= 1e-13 * std::abs(lambda)) break;
  }
  const double residual = 2.0 * (e0 - lambda) / n;
  return residual > 0 ? std::sqrt(residual) : 0.0;
}

}  // namespace tvm
