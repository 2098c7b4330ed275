// Trajectory affinity: closed form, independence of units, no NaN; and affinity-aware
// spreading on the generated humanoid keeps an edit of the forearm off the torso.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "pipeline/edit/affinity.h"
#include "pipeline/edit/edit_session.h"
#include "pipeline/synth/skeleton.h"
#include "synth/humanoid_generator.h"

namespace tvm {
namespace {

// Three centers on a line, spacing 1: 0 and 1 move together, 2 moves away from 0 and back.
std::vector<Points> threeCenters(float scale) {
  std::vector<Points> frames(3, Points(3, 3));
  frames[0] << 0, 0, 0, 1, 0, 0, 2, 0, 0;
  frames[1] << 0, 0, 0, 1, 0, 0, 5, 0, 0;
  frames[2] << 0, 0, 0, 1, 0, 0, 2, 0, 0;
  for (Points& p : frames)
    p *= scale;
  return frames;
}

std::vector<const Points*> pointers(const std::vector<Points>& frames) {
  std::vector<const Points*> p;
  for (const Points& f : frames)
    p.push_back(&f);
  return p;
}

TEST(EditAffinity, MatchesTheClosedForm) {
  const auto frames = threeCenters(1.0f);
  const TrajectoryAffinity a(pointers(frames), {4.0, 0.5});
  // Spacings: frame 0: (1 + 1 + 1)/3; frame 1: (1 + 1 + 4)/3; frame 2 like frame 0.
  const double s = (1.0 + 2.0 + 1.0) / 3.0;
  EXPECT_NEAR(a.spacing(), s, 1e-9);
  const auto row = a.row(0);
  EXPECT_EQ(row[0], 1.0f);
  EXPECT_NEAR(row[1], std::exp(-std::pow(1 / (4 * s), 2)), 1e-6);
  // Center 2: max distance 5; motion from frame 1 to 2 is −3 x while center 0 is still, so
  // no opposing motion with 0 (u_0 = 0).
  EXPECT_NEAR(row[2], std::exp(-std::pow(5 / (4 * s), 2)), 1e-6);
  // Rows of 2: with center 1 static too, again only the distance counts.
  EXPECT_NEAR(a.row(2)[1], std::exp(-std::pow(4 / (4 * s), 2)), 1e-6);
}

TEST(EditAffinity, OpposingMotionLowersTheAffinity) {
  std::vector<Points> frames(2, Points(2, 3));
  frames[0] << 0, 0, 0, 1, 0, 0;
  frames[1] << -0.1f, 0, 0, 1.1f, 0, 0;  // moving apart: u_0 · u_1 = −0.01
  const TrajectoryAffinity a(pointers(frames), {4.0, 0.5});
  const double s = (1.0 + 1.2) / 2;
  const double x = 1.2 / (4 * s), y = 0.01 / (0.25 * s * s);
  EXPECT_NEAR(a.row(0)[1], std::exp(-x * x - y * y), 1e-6);
}

TEST(EditAffinity, IndependentOfUnitsAndNeverNan) {
  const auto unit = threeCenters(1.0f);
  const TrajectoryAffinity reference(pointers(unit), {});
  for (float scale : {1e-6f, 1e-3f, 1e3f, 1e6f}) {
    const auto frames = threeCenters(scale);
    const TrajectoryAffinity a(pointers(frames), {});
    for (int e = 0; e < 3; ++e)
      for (int j = 0; j < 3; ++j)
        EXPECT_NEAR(a.row(e)[j], reference.row(e)[j], 1e-5) << scale;
  }
  // Far apart in spacing units: exactly 0, not NaN; and all centers in one point: no 0/0.
  std::vector<Points> far(2, Points(3, 3));
  far[0] << 0, 0, 0, 1e-3f, 0, 0, 1e30f, 0, 0;
  far[1] = far[0];
  const TrajectoryAffinity a(pointers(far), {});
  EXPECT_EQ(a.row(0)[2], 0.0f);
  EXPECT_FALSE(std::isnan(a.row(2)[0]));
  std::vector<Points> same(2, Points::Zero(3, 3));
  const TrajectoryAffinity b(pointers(same), {});
  for (float v : b.row(1))
    EXPECT_EQ(v, 1.0f);
}

// The humanoid's dominant bone at a point of frame f.
int boneAt(const synth::SynthSample& s, int frame, const Eigen::Vector3f& p) {
  std::vector<float> w;
  s.truth->posed(frame).boneWeights(p, w);
  return static_cast<int>(std::max_element(w.begin(), w.end()) - w.begin());
}

TEST(EditAffinity, ForearmEditLeavesTheTorsoAloneOnTheHumanoid) {
  // The touch clip: the right hand comes to rest on the belly and leaves — the published
  // failure case where a plain falloff bleeds from the arm into the torso.
  synth::SynthOptions o;
  o.clip = synth::Clip::Touch;
  o.frames = 24;
  o.vertices = 3000;
  o.centers = 600;
  const synth::SynthSample sample = synth::synthesize(o);
  Sequence seq;
  seq.name = "touch";
  seq.frames.resize(o.frames);  // filled in place (moving a Frame trips a GCC 12 warning)
  for (int f = 0; f < o.frames; ++f) {
    seq.frames[f].vertices = sample.meshes[f].vertices;
    seq.frames[f].triangles = sample.meshes[f].triangles;
    seq.frames[f].centers.emplace(sample.centers[f]);
  }
  const synth::Skeleton& skeleton = sample.truth->body().skeleton();
  const int forearm = skeleton.require("forearm_r");
  const int hand = skeleton.require("hand_r");
  const int spine = skeleton.require("spine"), pelvis = skeleton.require("pelvis");

  // The frame and forearm center closest to the torso.
  int editFrame = 0, effector = -1;
  float closest = std::numeric_limits<float>::max();
  std::vector<int> torso;
  for (int f = 0; f < o.frames; ++f) {
    const Points& c = sample.centers[f];
    std::vector<int> arm, body;
    for (int i = 0; i < c.rows(); ++i) {
      const int b = boneAt(sample, f, c.row(i).transpose());
      if (b == forearm) arm.push_back(i);
      if (b == spine || b == pelvis) body.push_back(i);
    }
    for (int i : arm)
      for (int j : body)
        if ((c.row(i) - c.row(j)).norm() < closest) {
          closest = (c.row(i) - c.row(j)).norm();
          editFrame = f, effector = i, torso = body;
        }
  }
  ASSERT_GE(effector, 0);
  (void)hand;

  EditSession session(seq);
  const double spacing = session.trajectoryAffinity().spacing();
  auto torsoMotion = [&](bool affinityAware) {
    EditSession s(seq);
    Stroke stroke;
    stroke.frame = editFrame;
    stroke.operation = TranslateCenter{effector, Eigen::Vector3f(0.0f, 0.0f, 0.1f)};
    stroke.brush.falloff = Falloff::gaussianRadius(std::max<double>(4 * spacing, 2 * closest));
    stroke.brush.affinityAware = affinityAware;
    s.commit(stroke);
    float worst = 0;
    for (int j : torso)
      worst = std::max(worst, s.centerState(editFrame).offsets.row(j).norm());
    // The effector itself moves fully either way.
    EXPECT_NEAR(s.centerState(editFrame).offsets.row(effector).norm(), 0.1f, 1e-6f);
    return worst;
  };
  const float plain = torsoMotion(false);
  const float aware = torsoMotion(true);
  RecordProperty("plain", std::to_string(plain));
  RecordProperty("aware", std::to_string(aware));
  EXPECT_GT(plain, 0.01f) << "the plain falloff should reach the torso here";
  EXPECT_LE(aware * 10, plain) << "plain " << plain << " affinity-aware " << aware;
}

}  // namespace
}  // namespace tvm
