#include "pipeline/edit/fold_guard.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

namespace tvm {

double brushSlope(const Brush& brush) {
  const double r = brush.falloff.radius;
  double slope = 0;
  switch (brush.falloff.shape) {
    case FalloffShape::Gaussian:
      // d/dd exp(−σ d²) is steepest at d = 1/√(2σ): √(2σ) e^(−1/2).
      slope = r > 0 ? std::sqrt(2.0 * brush.falloff.sigma()) * std::exp(-0.5)
                    : std::numeric_limits<double>::infinity();
      break;
    case FalloffShape::Wendland:
      // d/dx (1 − x)⁴ (4x + 1) = −20 x (1 − x)³, steepest at x = 1/4: 2.109375 / r.
      slope = r > 0 ? 2.109375 / r : std::numeric_limits<double>::infinity();
      break;
    case FalloffShape::Hard:
      slope = std::numeric_limits<double>::infinity();
      break;
    case FalloffShape::Constant:
      return 0.0;
  }
  const double stretch =
      Eigen::JacobiSVD<Eigen::Matrix3d>(brush.anisotropy.cast<double>()).singularValues()(0);
  return slope * std::abs(static_cast<double>(brush.strength)) * stretch;
}

FlowPlan planFlow(double displacement, double slope) {
  FlowPlan plan;
  const double steepness = displacement * slope;  // NaN for 0 · ∞: nothing moves
  if (!(steepness > 0)) return plan;
  plan.wouldFold = steepness >= 1.0;
  const double steps = std::ceil(2.0 * steepness);
  plan.steps = steps >= kMaxFlowSteps ? kMaxFlowSteps : std::max(1, static_cast<int>(steps));
  return plan;
}

double triangleQuality(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                       const Eigen::Vector3d& c) {
  const double edges = (b - a).squaredNorm() + (c - b).squaredNorm() + (a - c).squaredNorm();
  if (!(edges > 0)) return 0.0;
  return 2.0 * std::sqrt(3.0) * (b - a).cross(c - a).norm() / edges;
}

int countTurnedTriangles(const Points& before, const Points& after, const Triangles& triangles,
                         double degrees, double minQuality) {
  const double limit = std::cos(degrees * 3.14159265358979323846 / 180.0);
  int turned = 0;
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    auto corner = [&](const Points& p, int k) {
      return Eigen::Vector3d(p.row(triangles(t, k)).transpose().cast<double>());
    };
    const Eigen::Vector3d a = corner(before, 0), b = corner(before, 1), c = corner(before, 2);
    const Eigen::Vector3d n0 = (b - a).cross(c - a);
    if (n0.norm() == 0 || triangleQuality(a, b, c) < minQuality) continue;
    const Eigen::Vector3d a1 = corner(after, 0);
    const Eigen::Vector3d n1 = (corner(after, 1) - a1).cross(corner(after, 2) - a1);
    if (n1.norm() == 0 || n0.dot(n1) < limit * n0.norm() * n1.norm()) ++turned;
  }
  return turned;
}

bool anyTurned(const Points& before, const Points& after, const Triangles& triangles,
               const std::vector<char>& moved) {
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    const int i = triangles(t, 0), j = triangles(t, 1), k = triangles(t, 2);
    if (!moved[i] && !moved[j] && !moved[k]) continue;
    auto corner = [&](const Points& p, int v) {
      return Eigen::Vector3d(p.row(v).transpose().cast<double>());
    };
    const Eigen::Vector3d a = corner(before, i), b = corner(before, j), c = corner(before, k);
    const Eigen::Vector3d n0 = (b - a).cross(c - a);
    if (n0.norm() == 0 || triangleQuality(a, b, c) < kDegenerateQuality) continue;
    const Eigen::Vector3d a1 = corner(after, i);
    const Eigen::Vector3d n1 = (corner(after, j) - a1).cross(corner(after, k) - a1);
    if (!(n0.dot(n1) > 0)) return true;
  }
  return false;
}

}  // namespace tvm
