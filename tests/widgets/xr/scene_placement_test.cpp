// The scene's placement in the room: true size for metres, 1.7 m for unknown units, on the
// floor, in front of the head and facing it.
#include <gtest/gtest.h>

#include <cmath>

#include "widgets/xr/scene_placement.h"

namespace tvm {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::AlignedBox3d box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return Eigen::AlignedBox3d(lo, hi);
}

RigidPose headAt(const Eigen::Vector3d& position, double yaw) {
  return {Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY())), position};
}

TEST(ScenePlacement, ABodyInMetresStandsAtTrueSizeOnTheFloor) {
  const auto body = box({-0.3, 0.1, -0.2}, {0.4, 1.9, 0.3});  // 1.8 m tall, feet at 0.1
  const Similarity s = placeOnFloor(body, {}, headAt({0.5, 1.7, 0.2}, 0));
  EXPECT_EQ(s.scale, 1.0);
  EXPECT_NEAR(s.apply({0.05, 0.1, 0.05}).y(), 0, 1e-12);  // the sole is on the floor
  EXPECT_NEAR(s.apply({0.05, 1.9, 0.05}).y(), 1.8, 1e-12);
  // Its middle is 1.2 m ahead of the head (looking along −z), on the floor.
  EXPECT_TRUE(s.apply({0.05, 0.1, 0.05}).isApprox(Eigen::Vector3d(0.5, 0, 0.2 - 1.2), 1e-12));
}

TEST(ScenePlacement, UnknownUnitsAreScaledToTheFitHeight) {
  const auto pent = box({-20, -5, -8}, {20, 35, 8});  // 40 units tall: not metres
  const Similarity s = placeOnFloor(pent, {}, headAt({0, 1.6, 0}, 0));
  EXPECT_NEAR(s.scale, 1.7 / 40, 1e-15);
  EXPECT_NEAR(s.apply({0, 35, 0}).y() - s.apply({0, -5, 0}).y(), 1.7, 1e-12);
  EXPECT_NEAR(s.apply({0, -5, 0}).y(), 0, 1e-12);

  PlacementSettings trueSize;
  trueSize.size = SceneSize::TrueSize;
  EXPECT_EQ(placementScale(pent, trueSize), 1.0);
  PlacementSettings fit;
  fit.size = SceneSize::FitHeight;
  fit.fitHeight = 1.0;
  EXPECT_NEAR(placementScale(box({0, 0, 0}, {1, 1.8, 1}), fit), 1 / 1.8, 1e-15);
}

TEST(ScenePlacement, RecentreFacesTheHeadWhereverItLooks) {
  const auto body = box({-0.3, 0, -0.2}, {0.3, 1.8, 0.2});
  // The head turned 90° to the left (looking along the room's −x) at (2, 1.6, 1).
  const Similarity s = placeOnFloor(body, {}, headAt({2, 1.6, 1}, kPi / 2));
  const Eigen::Vector3d middle = s.apply({0, 0, 0});
  EXPECT_TRUE(middle.isApprox(Eigen::Vector3d(2 - 1.2, 0, 1), 1e-12));
  // The scene's front (+z) points back at the head (+x of the room).
  const Eigen::Vector3d front = s.apply({0, 0, 1}) - middle;
  EXPECT_TRUE(front.isApprox(Eigen::Vector3d(1, 0, 0), 1e-12)) << front.transpose();
  // Up stays up.
  EXPECT_TRUE((s.apply({0, 1, 0}) - middle).isApprox(Eigen::Vector3d(0, 1, 0), 1e-12));
}

}  // namespace
}  // namespace tvm
