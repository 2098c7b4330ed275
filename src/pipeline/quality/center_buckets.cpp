#include "pipeline/quality/center_buckets.h"

#include <numeric>

namespace tvm {

namespace {

// floor(t) clamped to [0, n − 1], NaN to 0: a cast of an out-of-range float is undefined.
int clampedIndex(double t, int n) {
  if (!(t > 0)) return 0;
  if (t >= n - 1) return n - 1;
  return static_cast<int>(t);
}

}  // namespace

CenterBuckets::CenterBuckets(const Points& centers, float bucketSize, int maxPerAxis)
    : size(bucketSize) {
  const Eigen::Index K = centers.rows();
  lo = centers.colwise().minCoeff().transpose();
  const Eigen::Vector3f extent = centers.colwise().maxCoeff().transpose() - lo;
  for (;; size = size > 0 ? 1.5f * size : 1.0f) {
    for (int a = 0; a < 3; ++a)
      dims[a] = clampedIndex(extent[a] / size, maxPerAxis) + 1;
    if (dims.cast<int64_t>().prod() <= 64 * static_cast<int64_t>(K) + 64) break;
  }
  std::vector<int32_t> bucket(static_cast<size_t>(K));
  start.assign(static_cast<size_t>(dims.prod()) + 1, 0);
  for (Eigen::Index c = 0; c < K; ++c) {
    const Eigen::Vector3i b = cell(centers.row(c).transpose());
    bucket[c] = b.x() + dims.x() * (b.y() + dims.y() * b.z());
    ++start[bucket[c] + 1];
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  id.resize(static_cast<size_t>(K));
  x.resize(id.size()), y.resize(id.size()), z.resize(id.size());
  std::vector<int32_t> fill(start.begin(), start.end() - 1);
  for (Eigen::Index c = 0; c < K; ++c) {
    const int32_t n = fill[bucket[c]]++;
    id[n] = static_cast<int32_t>(c);
    x[n] = centers(c, 0), y[n] = centers(c, 1), z[n] = centers(c, 2);
  }
}

Eigen::Vector3i CenterBuckets::cell(const Eigen::Vector3f& p) const {
  Eigen::Vector3i b;
  for (int a = 0; a < 3; ++a)
    b[a] = clampedIndex((p[a] - lo[a]) / size, dims[a]);
  return b;
}

int64_t CenterBuckets::occupied() const {
  int64_t n = 0;
  for (size_t k = 0; k + 1 < start.size(); ++k)
    n += start[k + 1] > start[k];
  return n;
}

}  // namespace tvm
