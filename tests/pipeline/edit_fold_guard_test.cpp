// No folded surfaces (issue 16 item 8): the brush's steepest slope against a numeric
// derivative, and on the generated humanoid a drag far beyond what a plain edit survives
// turns triangles over without the rule and none with it, while the effector still moves by
// the whole drag.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "edit_humanoid_helpers.h"
#include "pipeline/edit/edit_document.h"
#include "pipeline/edit/fold_guard.h"

namespace tvm {
namespace {

using test::humanoid;

double numericSlope(const Brush& brush) {
  double most = 0;
  const double r = brush.falloff.radius, h = r * 1e-5;
  for (double d = 0; d < 2 * r; d += h)
    most = std::max(most, std::abs(brush.falloff.weight(static_cast<float>(d + h)) -
                                   brush.falloff.weight(static_cast<float>(d))) /
                              h);
  return most * brush.strength;
}

TEST(EditFoldGuard, TheSlopeIsTheFalloffsSteepest) {
  for (FalloffShape shape : {FalloffShape::Gaussian, FalloffShape::Wendland}) {
    Brush b;
    b.falloff = {shape, 0.3};
    b.strength = 0.8f;
    EXPECT_NEAR(brushSlope(b), numericSlope(b), 0.01 * numericSlope(b)) << toString(shape);
    // A brush half as long along x falls twice as fast there.
    b.anisotropy = elongatedAlong(Eigen::Vector3f::UnitX(), 0.5f);
    EXPECT_NEAR(brushSlope(b), 2 * numericSlope(b), 0.02 * numericSlope(b)) << toString(shape);
  }
  Brush constant;
  constant.falloff = Falloff::constant();
  EXPECT_EQ(brushSlope(constant), 0.0);
  EXPECT_EQ(planFlow(0.1, 0.0).steps, 1);
  const FlowPlan plan = planFlow(1.0, 3.0);
  EXPECT_EQ(plan.steps, 6);
  EXPECT_TRUE(plan.wouldFold);
  EXPECT_FALSE(planFlow(0.1, 3.0).wouldFold);
}

// Non-degenerate: the iso-surface's slivers (an angle near 180°) turn with any motion.
constexpr double kNonDegenerate = 0.2;

struct Outcome {
  int worstTurned = 0;   // non-degenerate triangles turned by > 90°, worst frame
  int worstSlivers = 0;  // degenerate ones, worst frame
  float effectorMoved = 0;
  StrokeReport report;
};

Outcome dragBelly(const test::Humanoid& h, bool noFold, float radiusShare) {
  EditDocument doc(std::make_unique<EditSession>(h.sequence));
  const double r = defaultBrushRadius(doc.session().trajectoryAffinity().spacing());
  const Points c0 = doc.session().centers(0);
  Eigen::Index effector = 0;
  (c0.rowwise() - Eigen::RowVector3f(0.0f, 1.1f, 0.12f))
      .rowwise()
      .squaredNorm()
      .minCoeff(&effector);
  Brush brush;
  brush.falloff = Falloff::gaussianRadius(r);
  brush.noFold = noFold;
  const Eigen::Vector3f drag(static_cast<float>(radiusShare * r), 0, 0);
  doc.commit(doc.strokeOf(0, TranslateCenter{static_cast<int32_t>(effector), drag}, brush, {}));
  Outcome o;
  for (int f = 0; f < doc.session().frameCount(); ++f) {
    const Points after = doc.session().vertices(f);
    const Frame& frame = h.sequence.frames[f];
    const int good =
        countTurnedTriangles(frame.vertices, after, frame.triangles, 90.0, kNonDegenerate);
    o.worstTurned = std::max(o.worstTurned, good);
    o.worstSlivers = std::max(o.worstSlivers,
                              countTurnedTriangles(frame.vertices, after, frame.triangles) - good);
  }
  o.effectorMoved = doc.session().centerState(0).offsets.row(effector).norm() / drag.norm();
  o.report = doc.lastReport();
  return o;
}

TEST(EditFoldGuard, ALongDragFoldsThePlainSurfaceAndNotTheGuardedOne) {
  const test::Humanoid& h = humanoid(synth::Clip::Idle, 6, 4000, 700);
  const Outcome plain = dragBelly(h, false, 1.5f);
  const Outcome guarded = dragBelly(h, true, 1.5f);
  RecordProperty("plain_turned", plain.worstTurned);
  RecordProperty("guarded_turned", guarded.worstTurned);
  RecordProperty("flow_steps", guarded.report.flowSteps);
  std::cout << "drag of 1.5 radii: plain " << plain.worstTurned << " triangles turned over ("
            << plain.worstSlivers << " slivers), no-fold " << guarded.worstTurned << " ("
            << guarded.worstSlivers << " slivers, " << guarded.report.flowSteps << " steps)\n";
  EXPECT_GT(plain.worstTurned, 0) << "the drag should fold a plain edit";
  EXPECT_EQ(guarded.worstTurned, 0);
  EXPECT_TRUE(guarded.report.foldsAvoided);
  EXPECT_GT(guarded.report.flowSteps, 1);
  // Beyond the radius the rule wins over the drag, and the report says by how much.
  EXPECT_LT(guarded.report.kept, 1.0f);
  EXPECT_NEAR(guarded.effectorMoved, guarded.report.kept, 1e-3f);
  EXPECT_GT(guarded.effectorMoved, 0.5f);
  // A short drag needs no steps and moves as the plain edit does.
  const Outcome shortDrag = dragBelly(h, true, 0.2f);
  EXPECT_EQ(shortDrag.report.flowSteps, 1);
  EXPECT_FALSE(shortDrag.report.foldsAvoided);
}

}  // namespace
}  // namespace tvm
