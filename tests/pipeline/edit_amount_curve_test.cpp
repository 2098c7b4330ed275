// Edits that animate (issue 16 item 6): the amount curve against its closed forms, an
// animated edit's amount in every frame against the curve (on pent with ideal tracking,
// where the carried translation is known), and the log's record of it.
#include <gtest/gtest.h>

#include <cmath>

#include "edit_test_helpers.h"
#include "pipeline/edit/edit_log.h"
#include "pipeline/edit/edit_session.h"
#include "pipeline/edit/stroke_settings_json.h"
#include "pipeline/model/error.h"

namespace tvm {
namespace {

// 0 at 10 (easing), 1 at 20 (linear), 0.5 at 30 (held), 2 at 40.
AmountCurve growAndHold() {
  return {{{10, 0.0f, AmountEase::Smooth},
           {20, 1.0f, AmountEase::Linear},
           {30, 0.5f, AmountEase::Hold},
           {40, 2.0f, AmountEase::Smooth}}};
}

double expected(int f) {
  if (f <= 10) return 0;
  if (f < 20) {
    const double s = (f - 10) / 10.0;
    return 3 * s * s - 2 * s * s * s;
  }
  if (f < 30) return 1 - 0.5 * (f - 20) / 10.0;
  if (f < 40) return 0.5;
  return 2;
}

TEST(EditAmountCurve, KeysEaseLinearlyAndHoldAsTheirClosedForms) {
  const AmountCurve c = growAndHold();
  for (int f = -5; f <= 50; ++f)
    EXPECT_NEAR(c.at(f), expected(f), 1e-12) << "frame " << f;
  EXPECT_EQ(AmountCurve{}.at(7), 1.0);
}

TEST(EditAmountCurve, BadKeysAreRefusedByName) {
  AmountCurve c = growAndHold();
  c.keys[2].frame = 15;
  EXPECT_THROW(validateAmount(c), Error);
  c = growAndHold();
  c.keys[1].value = -1;
  EXPECT_THROW(validateAmount(c), Error);
}

TEST(EditAmountCurve, AnAnimatedEditsAmountInEveryFrameIsItsCurve) {
  const Sequence& seq = test::pentPerfectlyTracked();
  EditSession session(seq);
  Stroke s;
  s.frame = 12;
  const Eigen::Vector3f t(0.0f, 0.05f, 0.02f);
  s.operation = TranslateCenter{5, t};
  s.brush.falloff = Falloff::gaussianRadius(0.3);
  s.carry.amount = growAndHold();
  session.commit(s);
  for (int f = 0; f < session.frameCount(); ++f) {
    // Carried by the known rotation: R_f R_12ᵀ t, scaled by the curve.
    const Eigen::Vector3f want = static_cast<float>(expected(f)) *
                                 (test::pentRotation(f) * test::pentRotation(12).transpose() * t);
    const Eigen::Vector3f got = session.centerState(f).offsets.row(5).transpose();
    EXPECT_NEAR((got - want).norm(), 0.0f, 2e-3f * t.norm()) << "frame " << f;
    EXPECT_NEAR(got.norm() / t.norm(), expected(f), 1e-4) << "frame " << f;
  }
}

TEST(EditAmountCurve, TheLogRecordsTheCurveAndLeavesOtherStrokesAsTheyWere) {
  Stroke s;
  s.carry.amount = growAndHold();
  const nlohmann::json j = toJson(s);
  ASSERT_TRUE(j.at("carry").contains("amount"));
  const Stroke back = strokeFromJson(nlohmann::json::parse(j.dump()));
  ASSERT_EQ(back.carry.amount.keys.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(back.carry.amount.keys[i].frame, s.carry.amount.keys[i].frame);
    EXPECT_EQ(back.carry.amount.keys[i].value, s.carry.amount.keys[i].value);
    EXPECT_EQ(back.carry.amount.keys[i].ease, s.carry.amount.keys[i].ease);
  }
  // A stroke without a curve writes no "amount" (older logs keep their bytes).
  EXPECT_FALSE(toJson(Stroke{}).at("carry").contains("amount"));
  nlohmann::json bad = j;
  bad["carry"]["amount"]["keys"][0]["ease"] = "bouncy";
  EXPECT_THROW(strokeFromJson(bad), Error);
}

}  // namespace
}  // namespace tvm
