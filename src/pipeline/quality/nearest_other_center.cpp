#include "pipeline/quality/nearest_other_center.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "pipeline/quality/center_buckets.h"

namespace tvm {

namespace {

float squared(const Points& c, Eigen::Index i, Eigen::Index j) {
  const float dx = c(i, 0) - c(j, 0), dy = c(i, 1) - c(j, 1), dz = c(i, 2) - c(j, 2);
  return dx * dx + dy * dy + dz * dz;
}

}  // namespace

std::vector<float> nearestOtherDistances(const Points& c, std::span<const int> hint) {
  const Eigen::Index K = c.rows();
  if (K < 2) return {};
  const Eigen::Vector3f extent = c.colwise().maxCoeff() - c.colwise().minCoeff();
  // A first bucket size from the box, then one from the buckets the centers occupy: a body
  // fills a fraction of its box, and its centers sit that much closer.
  float size = std::max(std::cbrt(std::max(extent.prod(), 1e-30f) / static_cast<float>(K)),
                        extent.maxCoeff() / 256);
  size = std::max(std::cbrt(static_cast<float>(CenterBuckets(c, size, 256).occupied()) / K) * size,
                  extent.maxCoeff() / 256);
  const CenterBuckets b(c, std::max(size, 1e-30f), 256);

  std::vector<float> out(static_cast<size_t>(K));
  for (Eigen::Index i = 0; i < K; ++i) {
    // An upper bound first (the hint, else a neighbour in the center's own bucket row), then
    // every bucket that can hold a center nearer than it.
    float best = std::numeric_limits<float>::infinity();
    if (!hint.empty() && hint[i] >= 0 && hint[i] != i) best = squared(c, i, hint[i]);
    const Eigen::Vector3f p = c.row(i).transpose();
    const auto nearer = [&](int32_t begin, int32_t end) {
      for (int32_t n = begin; n < end; ++n)
        if (b.id[n] != i) best = std::min(best, squared(c, i, b.id[n]));
    };
    for (int r = 1; !(best < std::numeric_limits<float>::infinity()); ++r) {
      const float reach = static_cast<float>(r) * b.size;
      if (b.forEachSpan(p.array() - reach, p.array() + reach, nearer)) break;
    }
    // Every center nearer than sqrt(best) lies in the cube of that half-side around it.
    const float reach = std::sqrt(best) * (1 + 1e-6f);
    b.forEachSpan(p.array() - reach, p.array() + reach, nearer);
    out[i] = std::sqrt(best);
  }
  return out;
}

}  // namespace tvm
