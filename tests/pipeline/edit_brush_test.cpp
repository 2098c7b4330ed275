// Spread weights against closed forms: falloff × paint × affinity, locks, anisotropy.
#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/edit/brush.h"
#include "pipeline/model/error.h"

namespace tvm {
namespace {

TEST(EditBrush, WeightsAreFalloffTimesPaintTimesAffinityAndLocksAreZero) {
  Points c(4, 3);
  c << 0, 0, 0, 0.1f, 0, 0, 0, 0.2f, 0, 0, 0, 0.3f;
  Brush b;
  b.falloff = Falloff::gaussianRadius(0.5);
  b.strength = 0.8f;
  b.paint = {1.0f, 0.5f, 1.0f, 1.0f};
  b.locked = {2};
  b.affinityAware = true;
  const std::vector<float> affinity = {1.0f, 0.9f, 1.0f, 0.25f};
  const Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  std::vector<float> w;
  spreadWeights(c, {&origin, 1}, b, affinity, w);
  const double sigma = -std::log(0.01) / 0.25;
  EXPECT_NEAR(w[0], 0.8, 1e-6);
  EXPECT_NEAR(w[1], 0.8 * 0.5 * 0.9 * std::exp(-sigma * 0.01), 1e-6);
  EXPECT_EQ(w[2], 0.0f);
  EXPECT_NEAR(w[3], 0.8 * 0.25 * std::exp(-sigma * 0.09), 1e-6);
}

TEST(EditBrush, ElongatedBrushReachesFartherAlongItsAxis) {
  // Stretched 3× along y: a center at distance 0.3 along y weighs like one at 0.1 along x.
  Points c(2, 3);
  c << 0.1f, 0, 0, 0, 0.3f, 0;
  Brush b;
  b.falloff = Falloff::wendland(0.4);
  b.anisotropy = elongatedAlong(Eigen::Vector3f::UnitY(), 3.0f);
  const Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  std::vector<float> w;
  spreadWeights(c, {&origin, 1}, b, {}, w);
  EXPECT_NEAR(w[0], w[1], 1e-6f);
  EXPECT_NEAR(w[0], std::pow(0.75, 4) * 2.0, 1e-6);  // r = 0.25: (1 − r)⁴ (4r + 1)
}

TEST(EditBrush, SeveralOriginsUseTheNearestAndNegligibleWeightsAreZero) {
  Points c(3, 3);
  c << 0, 0, 0, 1, 0, 0, 10, 0, 0;
  Brush b;
  b.falloff = Falloff::gaussianRadius(0.5);
  const std::vector<Eigen::Vector3f> origins = {Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 0, 0)};
  std::vector<float> w;
  spreadWeights(c, origins, b, {}, w);
  EXPECT_EQ(w[0], 1.0f);
  EXPECT_EQ(w[1], 1.0f);
  EXPECT_EQ(w[2], 0.0f);  // exp(−σ 81) ≪ 1e-6
}

TEST(EditBrush, RejectsPaintAndLocksThatDoNotFit) {
  Points c = Points::Zero(3, 3);
  const Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  std::vector<float> w;
  Brush b;
  b.paint = {1.0f};
  EXPECT_THROW(spreadWeights(c, {&origin, 1}, b, {}, w), Error);
  b.paint = {1.0f, 2.0f, 0.0f};
  EXPECT_THROW(spreadWeights(c, {&origin, 1}, b, {}, w), Error);
  b.paint.clear();
  b.locked = {3};
  EXPECT_THROW(spreadWeights(c, {&origin, 1}, b, {}, w), Error);
}

}  // namespace
}  // namespace tvm
