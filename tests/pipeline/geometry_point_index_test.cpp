// The k-d tree's k nearest points against brute force.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "pipeline/geometry/point_index.h"

namespace tvm {
namespace {

TEST(GeometryPointIndex, KNearestMatchBruteForce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  Points points(500, 3);
  for (int i = 0; i < points.rows(); ++i)
    points.row(i) << u(rng), u(rng), u(rng);
  const PointIndex index(points);
  EXPECT_EQ(index.size(), 500);
  for (int q = 0; q < 50; ++q) {
    const Eigen::Vector3f query(u(rng), u(rng), u(rng));
    std::vector<std::pair<float, int>> all;
    for (int i = 0; i < points.rows(); ++i)
      all.push_back({(points.row(i).transpose() - query).squaredNorm(), i});
    std::sort(all.begin(), all.end());
    constexpr int k = 6;
    int32_t ids[k];
    float d2[k];
    ASSERT_EQ(index.nearest(query.data(), k, ids, d2), k);
    for (int j = 0; j < k; ++j) {
      EXPECT_NEAR(d2[j], all[j].first, 1e-6f) << "query " << q << ", neighbour " << j;
      EXPECT_NEAR((points.row(ids[j]).transpose() - query).squaredNorm(), all[j].first, 1e-6f);
    }
  }
  // Fewer points than asked for: all of them.
  const Points three = points.topRows(3);
  const PointIndex small(three);
  int32_t ids[5];
  float d2[5];
  EXPECT_EQ(small.nearest(points.row(0).data(), 5, ids, d2), 3);
}

}  // namespace
}  // namespace tvm
