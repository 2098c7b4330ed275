// Surface-anchored edits: the grabbed surface point follows the drag (issue 16 item 1),
// held to the drag itself on the generated humanoid, and the gain against a brute-force
// solve.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "edit_humanoid_helpers.h"
#include "edit_test_helpers.h"
#include "pipeline/edit/edit_document.h"
#include "pipeline/edit/fold_guard.h"
#include "pipeline/edit/surface_anchor.h"

namespace tvm {
namespace {

using test::humanoid;

// Σ w̄ min(1, g b) by bisection in double: the reference for the exact segment solve.
double followAt(const AnchorBinding& a, std::span<const float> b, double g) {
  double f = 0;
  for (size_t i = 0; i < a.centers.size(); ++i)
    f += a.weights[i] * std::min(1.0, g * b[a.centers[i]]);
  return f;
}

TEST(EditSurfaceAnchor, GainSolvesTheFollowEquation) {
  AnchorBinding a;
  a.centers = {0, 1, 2, 3};
  a.weights = {0.4f, 0.3f, 0.2f, 0.1f};
  const std::vector<std::vector<float>> cases = {
      {0.9f, 0.5f, 0.2f, 0.05f}, {1, 1, 1, 1}, {0.3f, 0.3f, 0.3f, 0.3f}, {0.01f, 0.8f, 0.6f, 0}};
  for (const std::vector<float>& b : cases) {
    const AnchorGain g = anchorGain(a, b);
    double lo = 0, hi = 1e6;
    for (int i = 0; i < 200; ++i)
      (followAt(a, b, 0.5 * (lo + hi)) < 1.0 ? lo : hi) = 0.5 * (lo + hi);
    if (followAt(a, b, 1e6) >= 1.0) {
      EXPECT_NEAR(g.gain, hi, 1e-4 * hi);
      EXPECT_FLOAT_EQ(g.follow, 1.0f);
    } else {
      // A locked center (b = 0) keeps its share: the point gets the rest.
      EXPECT_NEAR(g.follow, followAt(a, b, 1e6), 1e-6);
    }
  }
}

struct Grab {
  int vertex = 0;
  double radius = 0;
};

// A point on the belly, facing +z, in frame 0.
Grab bellyGrab(const Sequence& seq, double spacing) {
  const Points& v = seq.frames[0].vertices;
  Grab g;
  float front = -1e9f;
  for (int i = 0; i < v.rows(); ++i)
    if (std::abs(v(i, 0)) < 0.05f && v(i, 1) > 1.0f && v(i, 1) < 1.15f && v(i, 2) > front)
      front = v(i, 2), g.vertex = i;
  g.radius = defaultBrushRadius(spacing);
  return g;
}

TEST(EditSurfaceAnchor, TheGrabbedPointFollowsTheDragOnTheHumanoid) {
  const test::Humanoid& h = humanoid(synth::Clip::Idle, 6, 4000, 700);
  float worstError[2] = {0, 0};  // dual quaternion, linear
  for (Blending blending : {Blending::Linear, Blending::DualQuaternion}) {
    SessionSettings settings;
    settings.blending = blending;
    EditDocument probe(std::make_unique<EditSession>(h.sequence, settings));
    const Grab grab = bellyGrab(h.sequence, probe.session().trajectoryAffinity().spacing());
    const Eigen::Vector3f p = h.sequence.frames[0].vertices.row(grab.vertex).transpose();
    Brush brush;
    brush.falloff = Falloff::gaussianRadius(grab.radius);
    for (const Eigen::Vector3f& direction : {Eigen::Vector3f(1, 0, 0), Eigen::Vector3f(0, 0, 1),
                                             Eigen::Vector3f(0, 1, 1).normalized()})
      for (double share : {0.25, 0.5, 1.0}) {
        const Eigen::Vector3f drag = static_cast<float>(share * grab.radius) * direction;
        EditDocument doc(std::make_unique<EditSession>(h.sequence, settings));
        doc.commit(doc.anchoredStroke(0, p, TranslateCenter{0, drag}, brush, {}));
        const Eigen::Vector3f moved = doc.session().vertices(0).row(grab.vertex).transpose() - p;
        const float error = (moved - drag).norm() / drag.norm();
        float& worst = worstError[blending == Blending::Linear];
        worst = std::max(worst, error);
        EXPECT_LE(error, 0.1f) << toString(blending) << " drag " << drag.transpose() << " moved "
                               << moved.transpose();
        // Up to the brush radius the no-fold rule may trim the drag only slightly, and says so.
        EXPECT_GE(doc.lastReport().follow, 0.9f);
        EXPECT_EQ(doc.lastReport().follow < 1.0f, doc.lastReport().kept < 1.0f);
        // No non-degenerate triangle of any frame turns over (the iso-surface's slivers, of
        // quality < 0.2, may: fold_guard.h).
        for (int f = 0; f < doc.session().frameCount(); ++f)
          EXPECT_EQ(countTurnedTriangles(h.sequence.frames[f].vertices, doc.session().vertices(f),
                                         h.sequence.frames[f].triangles, 90.0, 0.2),
                    0)
              << "frame " << f << " drag " << drag.transpose();
        if (share == 1.0 && direction.x() == 1 && blending == Blending::Linear) {
          // The edit as it was before: the nearest center moved by the drag leaves the skin
          // behind (the "the surface moved at most 3.3 cm").
          EditDocument plain(std::make_unique<EditSession>(h.sequence, settings));
          plain.commit(plain.strokeOf(
              0, TranslateCenter{std::get<TranslateCenter>(doc.log()[0].operation).center, drag},
              brush, {}));
          const float before =
              (plain.session().vertices(0).row(grab.vertex).transpose() - p).norm();
          RecordProperty("plain_follow", std::to_string(before / drag.norm()));
          RecordProperty("anchored_error", std::to_string((moved - drag).norm() / drag.norm()));
          EXPECT_LT(before, 0.95f * drag.norm());
        }
      }
  }
  RecordProperty("linear_worst_error", std::to_string(worstError[1]));
  RecordProperty("dual_quaternion_worst_error", std::to_string(worstError[0]));
  std::cout << "grab: the point misses the drag by at most " << 100 * worstError[1]
            << " % (linear blending), " << 100 * worstError[0] << " % (dual quaternion)\n";
}

TEST(EditSurfaceAnchor, LockedCentersUnderThePointAreSaidToHoldItBack) {
  const test::Humanoid& h = humanoid(synth::Clip::Idle, 6, 4000, 700);
  EditDocument doc(std::make_unique<EditSession>(h.sequence));
  const Grab grab = bellyGrab(h.sequence, doc.session().trajectoryAffinity().spacing());
  const Eigen::Vector3f p = h.sequence.frames[0].vertices.row(grab.vertex).transpose();
  Brush brush;
  brush.falloff = Falloff::gaussianRadius(grab.radius);
  // Lock the center nearest the point: it cannot follow, so the point gets less.
  Stroke s = doc.anchoredStroke(0, p, TranslateCenter{0, Eigen::Vector3f(0.02f, 0, 0)}, brush, {});
  s.brush.locked = {std::get<TranslateCenter>(s.operation).center};
  StrokeReport report;
  doc.session().preview(0, s, nullptr, &report);
  EXPECT_LT(report.follow, 1.0f);
  EXPECT_GT(report.follow, 0.0f);
}

TEST(EditSurfaceAnchor, ADragPreviewsWhatItCommits) {
  // The mouse, a pen and a controller drive a grab the same way: begin, update, commit.
  const test::Humanoid& h = humanoid(synth::Clip::Idle, 6, 4000, 700);
  EditDocument doc(std::make_unique<EditSession>(h.sequence));
  const Grab grab = bellyGrab(h.sequence, doc.session().trajectoryAffinity().spacing());
  const Eigen::Vector3f p = h.sequence.frames[0].vertices.row(grab.vertex).transpose();
  Brush brush;
  brush.falloff = Falloff::gaussianRadius(grab.radius);
  const Stroke start =
      doc.anchoredStroke(0, p, TranslateCenter{0, Eigen::Vector3f::Zero()}, brush, {});
  const int32_t carrier = std::get<TranslateCenter>(start.operation).center;
  ASSERT_TRUE(doc.beginDrag(start));
  Eigen::Vector3f drag = Eigen::Vector3f::Zero();
  for (int step = 1; step <= 4; ++step) {
    drag = Eigen::Vector3f(0.25f * step * static_cast<float>(grab.radius), 0, 0);
    doc.updateDrag(TranslateCenter{carrier, drag});
    const Eigen::Vector3f shown = doc.previewVertices().row(grab.vertex).transpose() - p;
    EXPECT_LE((shown - drag).norm(), 0.1f * drag.norm()) << "step " << step;
  }
  const Points preview = doc.previewVertices();
  const StrokeReport report = doc.previewReport();
  ASSERT_TRUE(doc.commitDrag());
  EXPECT_TRUE(test::bitIdentical(doc.session().vertices(0), preview));
  EXPECT_EQ(doc.lastReport().flowSteps, report.flowSteps);
  EXPECT_EQ(doc.lastReport().kept, report.kept);
  ASSERT_TRUE(doc.log()[0].anchor.has_value());
  EXPECT_EQ(*doc.log()[0].anchor, p);
}

}  // namespace
}  // namespace tvm
