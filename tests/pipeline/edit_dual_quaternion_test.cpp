// Dual quaternions against rotation matrices and closed-form blends.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <vector>

#include "pipeline/edit/dual_quaternion.h"

namespace tvm {
namespace {

TEST(EditDualQuaternion, AppliesTheRigidMotionItWasMadeFrom) {
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::Quaternionf r = Eigen::Quaternionf::UnitRandom();
    const Eigen::Vector3f t = Eigen::Vector3f::Random();
    const Eigen::Vector3f p = Eigen::Vector3f::Random();
    const DualQuaternion q = DualQuaternion::fromRigid(r, t);
    EXPECT_LT((q.apply(p) - (r.toRotationMatrix() * p + t)).norm(), 1e-5f);
    EXPECT_LT((q.translation() - t).norm(), 1e-5f);
    // −q is the same motion.
    DualQuaternion n = q;
    n.real.coeffs() *= -1.0f;
    n.dual.coeffs() *= -1.0f;
    EXPECT_LT((n.apply(p) - q.apply(p)).norm(), 1e-5f);
  }
}

TEST(EditDualQuaternion, ReferenceFileConventionDualIsHalfTR) {
  // A pure translation t = (0.64, 0.54, −0.16) is stored as d = ½ t: (0.32, 0.27, −0.08, 0).
  DualQuaternion q;
  q.dual = Eigen::Quaternionf(0.0f, 0.32f, 0.27f, -0.08f);
  EXPECT_LT((q.translation() - Eigen::Vector3f(0.64f, 0.54f, -0.16f)).norm(), 1e-6f);
}

TEST(EditDualQuaternion, BlendOfTwoTurnsAboutOneAxisIsTheHalfwayTurn) {
  const Eigen::Vector3f pivot(0.3f, -1.0f, 2.0f);
  auto turn = [&](float angle) {
    const Eigen::Quaternionf r(Eigen::AngleAxisf(angle, Eigen::Vector3f::UnitY()));
    return DualQuaternion::fromRigid(r, pivot - r * pivot);  // about a line through pivot
  };
  const std::vector<DualQuaternion> qs = {turn(0.2f), turn(1.4f)};
  const std::vector<float> w = {0.5f, 0.5f};
  const DualQuaternion mid = blend(qs, w);
  const DualQuaternion expected = turn(0.8f);
  const Eigen::Vector3f p(1.0f, 0.5f, -0.25f);
  EXPECT_LT((mid.apply(p) - expected.apply(p)).norm(), 1e-5f);
}

TEST(EditDualQuaternion, BlendAlignsSignsOfAntipodalQuaternions) {
  // The same 104° turn stored with w > 0 and w < 0: the blend must be that turn, not the
  // degenerate zero quaternion (or a blend towards a full revolution).
  const Eigen::Quaternionf r(Eigen::AngleAxisf(1.82f, Eigen::Vector3f::UnitY()));
  DualQuaternion a = DualQuaternion::fromRigid(r, Eigen::Vector3f(0.1f, 0.0f, 0.0f));
  DualQuaternion b = a;
  b.real.coeffs() *= -1.0f;
  b.dual.coeffs() *= -1.0f;
  const std::vector<DualQuaternion> qs = {a, b};
  const std::vector<float> w = {0.3f, 0.7f};
  const Eigen::Vector3f p(1.0f, 2.0f, 3.0f);
  EXPECT_LT((blend(qs, w).apply(p) - a.apply(p)).norm(), 1e-5f);
}

}  // namespace
}  // namespace tvm
