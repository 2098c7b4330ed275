#include "pipeline/quality/nearest_other_center.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace tvm {

std::vector<float> nearestOtherDistances(const Points& c) {
  const Eigen::Index K = c.rows();
  if (K < 2) return {};
  const Eigen::Vector3f lo = c.colwise().minCoeff().transpose();
  const Eigen::Vector3f extent = c.colwise().maxCoeff().transpose() - lo;
  // About one center per bucket over the box's volume (flat boxes: over its largest face).
  const float volume = std::max({extent.prod(), extent.x() * extent.y(), extent.y() * extent.z(),
                                 extent.x() * extent.z(), 1e-30f});
  const float size = std::max(std::cbrt(volume / static_cast<float>(K)), extent.maxCoeff() / 256);
  Eigen::Vector3i dims;
  for (int a = 0; a < 3; ++a)
    dims[a] = std::clamp(static_cast<int>(extent[a] / std::max(size, 1e-30f)) + 1, 1, 256);
  const auto cellOf = [&](Eigen::Index i) {
    Eigen::Vector3i b;
    for (int a = 0; a < 3; ++a)
      b[a] = std::clamp(static_cast<int>((c(i, a) - lo[a]) / size), 0, dims[a] - 1);
    return b;
  };
  std::vector<int32_t> start(static_cast<size_t>(dims.prod()) + 1, 0), bucket(K), ids(K);
  for (Eigen::Index i = 0; i < K; ++i) {
    const Eigen::Vector3i b = cellOf(i);
    bucket[i] = b.x() + dims.x() * (b.y() + dims.y() * b.z());
    ++start[bucket[i] + 1];
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<int32_t> fill(start.begin(), start.end() - 1);
  for (Eigen::Index i = 0; i < K; ++i)
    ids[fill[bucket[i]]++] = static_cast<int32_t>(i);

  std::vector<float> out(static_cast<size_t>(K));
  for (Eigen::Index i = 0; i < K; ++i) {
    const Eigen::Vector3i b = cellOf(i);
    float best = std::numeric_limits<float>::infinity();
    // Ring r holds the buckets at Chebyshev distance r; every center beyond ring r is at
    // least r bucket sizes away (less the center's offset in its own bucket: (r − 1) · size).
    for (int r = 0;; ++r) {
      const float reach = static_cast<float>(r - 1) * size;
      if (reach > 0 && reach * reach > best) break;
      const Eigen::Vector3i a = (b.array() - r).max(0), e = (b.array() + r).min(dims.array() - 1);
      for (int z = a.z(); z <= e.z(); ++z)
        for (int y = a.y(); y <= e.y(); ++y)
          for (int x = a.x(); x <= e.x(); ++x) {
            if (std::max({std::abs(x - b.x()), std::abs(y - b.y()), std::abs(z - b.z())}) != r)
              continue;
            const int k = x + dims.x() * (y + dims.y() * z);
            for (int32_t n = start[k]; n < start[k + 1]; ++n) {
              if (ids[n] == i) continue;
              const float dx = c(i, 0) - c(ids[n], 0), dy = c(i, 1) - c(ids[n], 1),
                          dz = c(i, 2) - c(ids[n], 2);
              best = std::min(best, dx * dx + dy * dy + dz * dz);
            }
          }
      if (a == Eigen::Vector3i::Zero() && e == dims - Eigen::Vector3i::Ones()) break;
    }
    out[i] = std::sqrt(best);
  }
  return out;
}

}  // namespace tvm
