// Splitting a sequence into segments, relaxing a seam and stitching, against closed forms.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "pipeline/model/error.h"
#include "pipeline/segments/seam_relaxation.h"
#include "pipeline/segments/segment_plan.h"
#include "pipeline/segments/segment_stitching.h"

namespace tvm {
namespace {

TEST(SegmentsPlan, RangesOverlapByTheGivenFrames) {
  const std::vector<SegmentRange> plan = planSegments(10, 3, 2);
  ASSERT_EQ(plan.size(), 3u);
  EXPECT_EQ(plan[0].first, 0u);
  EXPECT_EQ(plan[0].end, 5u);
  EXPECT_EQ(plan[1].first, 3u);
  EXPECT_EQ(plan[1].end, 8u);
  EXPECT_EQ(plan[2].first, 6u);
  EXPECT_EQ(plan[2].end, 10u);
  EXPECT_EQ(planSegments(7, 1, 0).front().end, 7u);
  EXPECT_THROW(planSegments(10, 4, 2), Error);  // 2 frames apart: none of their own
  EXPECT_THROW(planSegments(10, 2, 0), Error);
  EXPECT_THROW(planSegments(10, 0, 2), Error);
}

TEST(SegmentsSeam, Percentile95IsTheNearestRank) {
  std::vector<double> values(100);
  std::iota(values.begin(), values.end(), 1.0);
  std::shuffle(values.begin(), values.end(), std::mt19937(3));
  EXPECT_EQ(percentile95(values), 95.0);
  EXPECT_EQ(percentile95({4.0}), 4.0);
  EXPECT_EQ(percentile95({}), 0.0);
}

// Centers moving along x by 1 a frame (2 on every tenth frame away from the seam, so their
// own p95 is 2); segment b is a copy offset by d = (0, 10, 0). Crossing over W frames moves
// them by 10 / (W + 1) a frame beyond their motion, at most 2 once W ≥ 4: with an overlap of
// 2 frames that takes 1 frame more on each side.
TEST(SegmentsSeam, WidensTheWindowUntilTheJumpIsNormalAndBlendsLinearly) {
  const int K = 3;
  const size_t n = 60;
  std::vector<Points> truth(n, Points::Zero(K, 3));
  for (size_t f = 1; f < n; ++f) {
    const bool fast = f % 10 == 0 && (f < 20 || f > 40);
    for (int i = 0; i < K; ++i) {
      truth[f].row(i) = truth[f - 1].row(i);
      truth[f](i, 0) += fast ? 2.0f : 1.0f;
      truth[f](i, 2) = float(i);
    }
  }
  const size_t bFirst = 30, aEnd = 32;
  std::vector<Points> a(truth.begin(), truth.begin() + aEnd);
  std::vector<Points> b(truth.begin() + bFirst, truth.end());
  for (Points& p : b)
    p.col(1).array() += 10.0f;
  std::vector<Points> out = truth;
  for (size_t f = bFirst; f < n; ++f)
    out[f] = b[f - bFirst];
  const SeamFigures fig = relaxSeam({0, &a}, {bFirst, &b}, 21, 40, out);
  EXPECT_EQ(fig.windowMax, 1);
  EXPECT_EQ(fig.windowMedian, 1);
  EXPECT_EQ(fig.centersAboveOwnP95, 0);
  EXPECT_NEAR(fig.normalP95, 2.0, 1e-6);
  EXPECT_NEAR(fig.switchJumpMax, 10.0, 1e-5);
  EXPECT_NEAR(fig.jumpMax, 2.0, 1e-5);
  EXPECT_NEAR(fig.stepMax, std::hypot(1.0, 2.0), 1e-5);
  EXPECT_NEAR(fig.matchRms, 10.0, 1e-5);
  EXPECT_EQ(fig.windowFirst, 29u);
  EXPECT_EQ(fig.windowEnd, 33u);
  // The window [29, 32]: a + (f − 28) / 5 · d inside, a before, b after.
  for (size_t f = 0; f < n; ++f)
    for (int i = 0; i < K; ++i) {
      const double w = f < 29 ? 0.0 : f > 32 ? 1.0 : double(f - 28) / 5.0;
      EXPECT_NEAR(out[f](i, 1), 10.0 * w, 1e-5) << "frame " << f;
      EXPECT_EQ(out[f](i, 0), truth[f](i, 0));
    }
}

// Two segments of one trajectory set, the second in a shuffled order and offset a little:
// the stitched centers are in the first's order, equal to it before the window and to the
// second after it, and the transforms of a rigid translation are that translation.
TEST(SegmentsStitching, RestoresTheFirstSegmentsOrderAndRefitsTransforms) {
  const int K = 40;
  const size_t n = 40;
  std::mt19937 random(2);
  std::vector<Points> truth(n, Points(K, 3));
  for (int i = 0; i < K; ++i)
    truth[0].row(i) << float(i % 4), float((i / 4) % 5), float(i / 20);
  for (size_t f = 1; f < n; ++f)
    truth[f] = truth[f - 1].rowwise() + Eigen::RowVector3f(0.05f, 0.0f, 0.0f);
  const std::vector<SegmentRange> plan = planSegments(n, 2, 3);
  std::vector<int> shuffle(K);
  std::iota(shuffle.begin(), shuffle.end(), 0);
  std::shuffle(shuffle.begin(), shuffle.end(), random);
  std::vector<SegmentTracking> segments(2);
  for (size_t k = 0; k < 2; ++k) {
    segments[k].range = plan[k];
    for (size_t f = plan[k].first; f < plan[k].end; ++f) {
      Points p(K, 3);
      for (int i = 0; i < K; ++i)
        p.row(k == 0 ? i : shuffle[size_t(i)]) =
            truth[f].row(i) + Eigen::RowVector3f(0, k == 0 ? 0.0f : 0.02f, 0);
      segments[k].centers.push_back(p);
      segments[k].transforms.emplace_back(size_t(K));
    }
  }
  const StitchedTracking s = stitchSegments(segments);
  ASSERT_EQ(s.centers.size(), n);
  ASSERT_EQ(s.seams.size(), 1u);
  EXPECT_EQ(s.order[1], shuffle);
  const SeamFigures& seam = s.seams[0];
  for (size_t f = 0; f < n; ++f) {
    const float y = f < seam.windowFirst ? 0.0f : f >= seam.windowEnd ? 0.02f : -1.0f;
    if (y < 0) continue;  // inside the window: the blend, checked above
    for (int i = 0; i < K; ++i)
      EXPECT_NEAR(s.centers[f](i, 1), truth[f](i, 1) + y, 1e-6) << "frame " << f;
  }
  for (size_t f = seam.windowFirst; f <= seam.windowEnd; ++f) {
    const Eigen::Vector3f step = (s.centers[f].row(0) - s.centers[f - 1].row(0)).transpose();
    for (int i = 0; i < K; ++i) {
      EXPECT_TRUE(s.transforms[f][size_t(i)].rotation.isIdentity(1e-4f)) << "frame " << f;
      EXPECT_TRUE(s.transforms[f][size_t(i)].translation.isApprox(step, 1e-3f));
    }
  }
}

}  // namespace
}  // namespace tvm
