// The assignment that matches two segments' centers, against brute force over every
// permutation of small cases.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "pipeline/model/error.h"
#include "pipeline/segments/center_matching.h"

namespace tvm {
namespace {

double bruteForceMinimum(const Eigen::MatrixXd& cost) {
  std::vector<int> p(static_cast<size_t>(cost.rows()));
  std::iota(p.begin(), p.end(), 0);
  double best = HUGE_VAL;
  do {
    best = std::min(best, assignmentCost(cost, p));
  } while (std::next_permutation(p.begin(), p.end()));
  return best;
}

TEST(SegmentsCenterMatching, EqualsBruteForceOnSmallRandomCosts) {
  std::mt19937 random(5);
  std::uniform_real_distribution<double> uniform(0.0, 10.0);
  for (int K = 1; K <= 7; ++K) {
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::MatrixXd cost(K, K);
      for (int i = 0; i < K; ++i)
        for (int j = 0; j < K; ++j)
          cost(i, j) = uniform(random);
      const std::vector<int> match = optimalAssignment(cost);
      std::vector<int> sorted = match;
      std::sort(sorted.begin(), sorted.end());
      for (int i = 0; i < K; ++i)
        ASSERT_EQ(sorted[static_cast<size_t>(i)], i);  // a permutation
      // Exact up to the integer rounding of the costs (K units of max / 2³⁰).
      EXPECT_NEAR(assignmentCost(cost, match), bruteForceMinimum(cost), K * 10.0 / (1 << 30))
          << "K " << K << " trial " << trial;
    }
  }
}

TEST(SegmentsCenterMatching, CostsAreSummedSquaredDistancesOverTheFrames) {
  Points a0(2, 3), a1(2, 3), b0(2, 3), b1(2, 3);
  a0 << 0, 0, 0, 1, 0, 0;
  a1 << 0, 1, 0, 1, 1, 0;
  b0 << 1, 0, 0, 0, 0, 2;
  b1 << 1, 1, 0, 0, 1, 2;
  const Eigen::MatrixXd cost = matchingCosts({a0, a1}, {b0, b1});
  EXPECT_NEAR(cost(0, 0), 2.0, 1e-6);  // 1 + 1
  EXPECT_NEAR(cost(0, 1), 8.0, 1e-6);  // 4 + 4
  EXPECT_NEAR(cost(1, 0), 0.0, 1e-6);
  EXPECT_NEAR(cost(1, 1), 10.0, 1e-6);  // (1 + 4) × 2
  EXPECT_EQ(matchCenters({a0, a1}, {b0, b1}), (std::vector<int>{1, 0}));
}

TEST(SegmentsCenterMatching, RecoversAShuffledJitteredSampling) {
  std::mt19937 random(11);
  std::normal_distribution<float> jitter(0.0f, 0.05f);
  std::uniform_real_distribution<float> uniform(0.0f, 10.0f);
  const int K = 300;
  Points a(K, 3), b(K, 3);
  std::vector<int> shuffle(K);
  std::iota(shuffle.begin(), shuffle.end(), 0);
  std::shuffle(shuffle.begin(), shuffle.end(), random);
  // Centers on a grid of spacing 1, so a jitter of 0.05 never makes another one nearer.
  for (int i = 0; i < K; ++i)
    a.row(i) << float(i % 10), float((i / 10) % 10), float(i / 100);
  for (int i = 0; i < K; ++i)
    b.row(shuffle[static_cast<size_t>(i)]) =
        a.row(i) + Eigen::RowVector3f(jitter(random), jitter(random), jitter(random));
  const std::vector<int> match = matchCenters({a}, {b});
  for (int i = 0; i < K; ++i)
    EXPECT_EQ(match[static_cast<size_t>(i)], shuffle[static_cast<size_t>(i)]);
  (void)uniform;
}

TEST(SegmentsCenterMatching, RefusesDifferentCounts) {
  EXPECT_THROW(matchCenters({Points::Zero(3, 3)}, {Points::Zero(4, 3)}), Error);
  EXPECT_THROW(matchCenters({}, {}), Error);
}

}  // namespace
}  // namespace tvm
