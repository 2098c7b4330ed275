// Carrying edits on pent, whose ground truth is a rigid rotation about y by 360/49° per
// frame: an edit of frame 0 must appear in frame k turned by k · 360/49°.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "edit_test_helpers.h"
#include "enum_names_checks.h"
#include "pipeline/edit/carry.h"
#include "pipeline/edit/edit_session.h"
#include "pipeline/geometry/kabsch.h"

namespace tvm {
namespace {

using test::azimuthDegrees;
using test::pent;
using test::pentRotation;

// A center far from the axis, where the rotation is best determined.
int outerCenter(const Sequence& seq) {
  const Points& c = *seq.frames[0].centers;
  int best = 0;
  for (int i = 0; i < c.rows(); ++i)
    if (c(i, 0) * c(i, 0) + c(i, 2) * c(i, 2) > c(best, 0) * c(best, 0) + c(best, 2) * c(best, 2))
      best = i;
  return best;
}

Stroke translation(int effector, CarryMethod method, int neighbors) {
  Stroke s;
  s.frame = 0;
  s.operation = TranslateCenter{effector, Eigen::Vector3f(0.08f, 0.03f, -0.05f)};
  s.brush.falloff = Falloff::gaussianRadius(0.3);
  s.carry.method = method;
  s.carry.neighbors = neighbors;
  return s;
}

class EditCarryPent : public ::testing::TestWithParam<CarryMethod> {};

TEST_P(EditCarryPent, TranslationOfFrameZeroTurnsWithThePrism) {
  TVM_REQUIRE_SHARED(dir, "pent");
  const Sequence& seq = test::pentPerfectlyTracked();
  EditSession session(seq);
  const int e = outerCenter(seq);
  const Stroke s = translation(e, GetParam(), 8);
  const Eigen::Vector3f t = std::get<TranslateCenter>(s.operation).translation;
  session.commit(s);
  for (int k = 1; k < session.frameCount(); ++k) {
    const Eigen::Vector3f carried = session.centerState(k).offsets.row(e).transpose();
    EXPECT_LT(azimuthDegrees(pentRotation(k) * t, carried), 0.5) << "frame " << k;
    EXPECT_LT((carried - pentRotation(k) * t).norm(), 1e-3f * t.norm()) << "frame " << k;
  }
}

// The issue asks for < 0.5° on pent. That holds on ideal tracking (the test above), but not
// on the SHIPPED centers, which deviate from the ground truth by themselves: the best rigid
// fit of all 1000 centers from frame 0 to frame k (Eigen::umeyama) is off by 5.5° in frame
// 1, 2° in frame 2 and 0.5–1.4° later, so no carry computed from them can do better than
// that fit. Measured excess over that fit's own error, worst frame: 8 neighbours 5.4°, 64
// neighbours 0.5° (published) / 0.7° (rigid), 256: 0.11° / 0.26°, all 1000: 0.001° / 0.25°
// (the rigid carry weights neighbours by affinity, so it is not the uniform fit).
struct ShippedCase {
  int neighbors;
  double published, rigid;  // allowed excess over the tracking's own error, degrees
};

void expectCarryNearTheTrackingsOwnFit(CarryMethod method, const ShippedCase& c) {
  EditSession session(pent());
  const int e = outerCenter(pent());
  const Stroke s = translation(e, method, c.neighbors);
  const double allowed = method == CarryMethod::ChainedKabsch ? c.published : c.rigid;
  const Eigen::Vector3f t = std::get<TranslateCenter>(s.operation).translation;
  session.commit(s);
  const Eigen::Matrix3Xd c0 = pent().frames[0].centers->cast<double>().transpose();
  for (int k = 1; k < session.frameCount(); ++k) {
    const Eigen::Matrix3Xd ck = pent().frames[k].centers->cast<double>().transpose();
    const Eigen::Matrix3f fit = Eigen::umeyama(c0, ck, false).topLeftCorner<3, 3>().cast<float>();
    const double trackingError = azimuthDegrees(pentRotation(k) * t, fit * t);
    const Eigen::Vector3f carried = session.centerState(k).offsets.row(e).transpose();
    EXPECT_LT(azimuthDegrees(pentRotation(k) * t, carried), trackingError + allowed)
        << "frame " << k << ", " << c.neighbors << " neighbours";
  }
}

TEST_P(EditCarryPent, OnTheShippedTrackingTheCarryIsAsGoodAsTheTrackingItself) {
  TVM_REQUIRE_SHARED(dir, "pent");
  // 64 neighbours: within 1° of the tracking's own fit (neighbourhood noise); all centers:
  // the published carry is that fit.
  for (const ShippedCase& c : {ShippedCase{64, 1.0, 1.0}, ShippedCase{1000, 0.05, 0.5}})
    expectCarryNearTheTrackingsOwnFit(GetParam(), c);
}

TEST_P(EditCarryPent, RotationEditKeepsTurningAboutTheCarriedAxis) {
  TVM_REQUIRE_SHARED(dir, "pent");
  const Sequence& seq = test::pentPerfectlyTracked();
  SessionSettings settings;
  settings.blending = Blending::DualQuaternion;
  EditSession session(seq, settings);
  const int e = outerCenter(seq);
  Stroke s;
  s.operation = RotateAbout{Eigen::Vector3f::UnitX(), 0.5f, e, Eigen::Vector3f::Zero()};
  s.brush.falloff = Falloff::gaussianRadius(0.3);
  s.carry.method = GetParam();
  session.commit(s);
  for (int k = 1; k < session.frameCount(); ++k) {
    // The pivot center turns by the whole rotation, about R_k x̂ in frame k, and a
    // neighbour's displacement is frame 0's displacement turned by R_k.
    const Eigen::AngleAxisf turn(session.centerState(k).rotations[e]);
    EXPECT_NEAR(turn.angle(), 0.5f, 1e-4f) << k;
    const Eigen::Vector3f expectedAxis = pentRotation(k) * Eigen::Vector3f::UnitX();
    EXPECT_LT(azimuthDegrees(expectedAxis, turn.axis()), 0.5) << "frame " << k;
    EXPECT_LT((turn.axis() - expectedAxis).norm(), 1e-3f) << k;
    for (int j = 0; j < session.centerCount(); j += 97) {
      const Eigen::Vector3f d0 = session.centerState(0).offsets.row(j).transpose();
      const Eigen::Vector3f dk = session.centerState(k).offsets.row(j).transpose();
      EXPECT_LT((dk - pentRotation(k) * d0).norm(), 1e-4f) << k << " " << j;
    }
  }
  EXPECT_TRUE(session.centerState(0).offsets.row(e).isZero(1e-6f));
}

INSTANTIATE_TEST_SUITE_P(BothMethods, EditCarryPent,
                         ::testing::Values(CarryMethod::ChainedKabsch, CarryMethod::Rigid));

TEST(EditCarry, KabschNeighboursAreTheNearestByBruteForce) {
  Points c(6, 3);
  c << 0, 0, 0, 5, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0, 3, 9, 9, 9;
  const CenterPositions at = [&](int, int i) { return Eigen::Vector3f(c.row(i).transpose()); };
  EXPECT_EQ(nearestNeighbors(at, 0, 6, 0, 3), (std::vector<int32_t>{0, 2, 3}));
  const std::vector<float> affinity = {1.0f, 0.2f, 0.9f, 0.0f, 0.5f, 0.9f};
  EXPECT_EQ(mostAffineNeighbors(affinity, 0, 4), (std::vector<int32_t>{0, 2, 5, 4}));
}

// Named by what they do; "published", the name before, still reads (old logs and presets).
TEST(EditCarry, OneNamePerMethodAndTheOldNameStillReads) {
  test::expectEnumNames(
      carryMethodNames(), "carry method",
      {{CarryMethod::ChainedKabsch, "chained-kabsch"}, {CarryMethod::Rigid, "rigid"}},
      {{"published", CarryMethod::ChainedKabsch}});
  EXPECT_EQ(carryMethodFromString("published"), CarryMethod::ChainedKabsch);
  EXPECT_EQ(toString(CarryMethod::Rigid), "rigid");
}
}  // namespace
}  // namespace tvm
