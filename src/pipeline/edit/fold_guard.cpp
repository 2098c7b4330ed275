#include "pipeline/edit/fold_guard.h"

#include <Eigen/SVD>
#include <Eigen/Geometry>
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

int countTurnedTriangles(const Points& before, const Points& after, const Triangles& triangles,
                         double degrees) {
  const double limit = std::cos(degrees * 3.14159265358979323846 / 180.0);
  int turned = 0;
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    auto normal = [&](const Points& p) {
      const Eigen::Vector3d a = p.row(triangles(t, 0)).transpose().cast<double>();
      const Eigen::Vector3d b = p.row(triangles(t, 1)).transpose().cast<double>();
      const Eigen::Vector3d c = p.row(triangles(t, 2)).transpose().cast<double>();
      return Eigen::Vector3d((b - a).cross(c - a));
    };
    const Eigen::Vector3d n0 = normal(before), n1 = normal(after);
    if (n0.norm() == 0) continue;
    if (n1.norm() == 0 || n0.dot(n1) < limit * n0.norm() * n1.norm()) ++turned;
  }
  return turned;
}

}  // namespace tvm
