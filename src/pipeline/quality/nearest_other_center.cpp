#include "pipeline/quality/nearest_other_center.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace tvm {

namespace {

// floor(t) clamped to [0, n − 1], NaN to 0: a cast of an out-of-range float is undefined.
int clampedIndex(double t, int n) {
  if (!(t > 0)) return 0;
  if (t >= n - 1) return n - 1;
  return static_cast<int>(t);
}

// The centers in buckets of about one center per occupied bucket.
struct Buckets {
  Eigen::Vector3f lo;
  float size = 1;
  Eigen::Vector3i dims;
  std::vector<int32_t> start, ids;

  Buckets(const Points& c, float bucketSize) : size(bucketSize) {
    const Eigen::Index K = c.rows();
    lo = c.colwise().minCoeff().transpose();
    const Eigen::Vector3f extent = c.colwise().maxCoeff().transpose() - lo;
    // At most ~64 buckets per center, whatever the size asked for (a tiny or degenerate one).
    for (;; size = size > 0 ? 1.5f * size : 1.0f) {
      for (int a = 0; a < 3; ++a)
        dims[a] = clampedIndex(extent[a] / size, 256) + 1;
      if (dims.cast<int64_t>().prod() <= 64 * static_cast<int64_t>(K) + 64) break;
    }
    std::vector<int32_t> bucket(static_cast<size_t>(K));
    start.assign(static_cast<size_t>(dims.prod()) + 1, 0);
    for (Eigen::Index i = 0; i < K; ++i) {
      const Eigen::Vector3i b = cell(c.row(i).transpose());
      bucket[i] = b.x() + dims.x() * (b.y() + dims.y() * b.z());
      ++start[bucket[i] + 1];
    }
    std::partial_sum(start.begin(), start.end(), start.begin());
    ids.resize(static_cast<size_t>(K));
    std::vector<int32_t> fill(start.begin(), start.end() - 1);
    for (Eigen::Index i = 0; i < K; ++i)
      ids[fill[bucket[i]]++] = static_cast<int32_t>(i);
  }
  Eigen::Vector3i cell(const Eigen::Vector3f& p) const {
    Eigen::Vector3i b;
    for (int a = 0; a < 3; ++a)
      b[a] = clampedIndex((p[a] - lo[a]) / size, dims[a]);
    return b;
  }
  int64_t occupied() const {
    int64_t n = 0;
    for (size_t k = 0; k + 1 < start.size(); ++k)
      n += start[k + 1] > start[k];
    return n;
  }
};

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
  size = std::max(std::cbrt(static_cast<float>(Buckets(c, size).occupied()) / K) * size,
                  extent.maxCoeff() / 256);
  const Buckets b(c, std::max(size, 1e-30f));

  std::vector<float> out(static_cast<size_t>(K));
  for (Eigen::Index i = 0; i < K; ++i) {
    // An upper bound first (the hint, else a neighbour in the center's own bucket row), then
    // every bucket that can hold a center nearer than it.
    float best = std::numeric_limits<float>::infinity();
    if (!hint.empty() && hint[i] >= 0 && hint[i] != i) best = squared(c, i, hint[i]);
    for (int r = 1; !(best < std::numeric_limits<float>::infinity()); ++r) {
      const float reach = static_cast<float>(r) * b.size;
      const Eigen::Vector3f p = c.row(i).transpose();
      const Eigen::Vector3i lo = b.cell(p.array() - reach), hi = b.cell(p.array() + reach);
      for (int z = lo.z(); z <= hi.z(); ++z)
        for (int y = lo.y(); y <= hi.y(); ++y)
          for (int x = lo.x(); x <= hi.x(); ++x) {
            const int k = x + b.dims.x() * (y + b.dims.y() * z);
            for (int32_t n = b.start[k]; n < b.start[k + 1]; ++n)
              if (b.ids[n] != i) best = std::min(best, squared(c, i, b.ids[n]));
          }
      if (lo == Eigen::Vector3i::Zero() && hi == b.dims - Eigen::Vector3i::Ones()) break;
    }
    // Every center nearer than sqrt(best) lies in the cube of that half-side around it.
    const float reach = std::sqrt(best) * (1 + 1e-6f);
    const Eigen::Vector3f p = c.row(i).transpose();
    const Eigen::Vector3i lo = b.cell(p.array() - reach), hi = b.cell(p.array() + reach);
    for (int z = lo.z(); z <= hi.z(); ++z)
      for (int y = lo.y(); y <= hi.y(); ++y)
        for (int x = lo.x(); x <= hi.x(); ++x) {
          const int k = x + b.dims.x() * (y + b.dims.y() * z);
          for (int32_t n = b.start[k]; n < b.start[k + 1]; ++n)
            if (b.ids[n] != i) best = std::min(best, squared(c, i, b.ids[n]));
        }
    out[i] = std::sqrt(best);
  }
  return out;
}

}  // namespace tvm
