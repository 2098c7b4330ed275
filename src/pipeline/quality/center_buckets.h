#pragma once
// The centers of one frame bucketed on a regular grid over their bounding box, their indices
// and coordinates sorted by bucket (x fastest), so the buckets of one row of a box are one
// contiguous span. Shared by the nearest-center cell counts and the nearest-other-center
// distances, which both search the buckets around a point ring by ring.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "pipeline/model/sequence.h"

namespace tvm {

struct CenterBuckets {
  Eigen::Vector3f lo;
  float size = 1;  // a bucket's side, after the cap below
  Eigen::Vector3i dims = Eigen::Vector3i::Ones();
  std::vector<int32_t> start;  // bucket k holds positions start[k] … start[k + 1] − 1
  std::vector<int32_t> id;     // the center at each position
  std::vector<float> x, y, z;  // its coordinates

  // Buckets of about `bucketSize`, grown until there are at most ~64 per center (a tiny,
  // degenerate or non-finite size asked for) and `maxPerAxis` along any axis.
  CenterBuckets(const Points& centers, float bucketSize, int maxPerAxis);

  Eigen::Vector3i cell(const Eigen::Vector3f& p) const;
  int64_t occupied() const;  // buckets holding at least one center

  // Calls f(begin, end) for the span of every row of buckets meeting the box [from, to];
  // returns whether those buckets are all there are.
  template <typename F>
  bool forEachSpan(const Eigen::Vector3f& from, const Eigen::Vector3f& to, F&& f) const {
    const Eigen::Vector3i a = cell(from), b = cell(to);
    for (int k = a.z(); k <= b.z(); ++k)
      for (int j = a.y(); j <= b.y(); ++j) {
        const int row = dims.x() * (j + dims.y() * k);
        f(start[row + a.x()], start[row + b.x() + 1]);
      }
    return a == Eigen::Vector3i::Zero() && b == (dims - Eigen::Vector3i::Ones());
  }
};

}  // namespace tvm
