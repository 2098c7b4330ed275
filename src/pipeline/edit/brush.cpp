#include "pipeline/edit/brush.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "pipeline/model/error.h"

namespace tvm {

Eigen::Matrix3f elongatedAlong(const Eigen::Vector3f& axis, float factor) {
  const Eigen::Vector3f u = axis.normalized();
  return Eigen::Matrix3f::Identity() + (1.0f / factor - 1.0f) * u * u.transpose();
}

double defaultBrushRadius(double meanSpacing) {
  return 3.0 * meanSpacing;
}

void validateBrush(const Brush& brush, int centers) {
  if (!brush.paint.empty() && static_cast<int>(brush.paint.size()) != centers)
    throw Error("brush paint has " + std::to_string(brush.paint.size()) +
                " weights, expected one per center (" + std::to_string(centers) + ")");
  for (float p : brush.paint)
    if (!(p >= 0.0f && p <= 1.0f)) throw Error("brush paint weights must be in [0, 1]");
  for (int32_t c : brush.locked)
    if (c < 0 || c >= centers)
      throw Error("locked center " + std::to_string(c) + " out of range (0.." +
                  std::to_string(centers - 1) + ")");
  if (!std::isfinite(brush.strength)) throw Error("brush strength must be finite");
  if (!(brush.falloff.radius >= 0) || !std::isfinite(brush.falloff.radius))
    throw Error("brush radius must be finite and not negative");
}

void spreadWeights(const Points& centers, std::span<const Eigen::Vector3f> origins,
                   const Brush& brush, std::span<const float> affinity,
                   std::vector<float>& weights) {
  const int k = static_cast<int>(centers.rows());
  validateBrush(brush, k);
  weights.assign(k, 0.0f);
  const bool round = brush.anisotropy.isIdentity(0.0f);
  for (int j = 0; j < k; ++j) {
    const Eigen::Vector3f c = centers.row(j).transpose();
    float d2 = std::numeric_limits<float>::infinity();
    for (const Eigen::Vector3f& o : origins)
      d2 = std::min(d2, round ? (c - o).squaredNorm() : (brush.anisotropy * (c - o)).squaredNorm());
    float w = brush.strength * brush.falloff.weightSquared(d2);
    if (!brush.paint.empty()) w *= brush.paint[j];
    if (brush.affinityAware && !affinity.empty()) w *= affinity[j];
    weights[j] = std::abs(w) < brush.negligible ? 0.0f : w;
  }
  for (int32_t c : brush.locked)
    weights[c] = 0.0f;
}

}  // namespace tvm
