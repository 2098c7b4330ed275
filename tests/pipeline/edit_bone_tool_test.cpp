// The bone tool on the generated humanoid (issue 16 item 4): bending the forearm 30° about the
// elbow turns the ground-truth forearm by 30° about the ground-truth elbow axis in every frame
// (the skeleton carries the axis, the editor carries it by the bone's own centers), while the
// upper arm stays.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "edit_humanoid_helpers.h"
#include "pipeline/edit/edit_document.h"
#include "pipeline/edit/edit_log.h"

namespace tvm {
namespace {

using test::dominantBone;
using test::humanoid;

struct Elbow {
  Eigen::Vector3f point, axis;
};

// The elbow joint and the forearm's rest left-right axis as the skeleton poses them in `frame`.
Elbow elbowOf(const synth::SynthSample& s, int frame, int forearm) {
  const RigidTransform& t = s.truth->pose(frame)[forearm];
  const synth::Bone& bone = s.truth->body().skeleton().bone(forearm);
  return {synth::apply(t, bone.joint), (t.rotation * Eigen::Vector3f::UnitX()).normalized()};
}

// Signed angle (degrees) p turns by about the line (o, axis) to q.
double turnAbout(const Eigen::Vector3f& o, const Eigen::Vector3f& axis, const Eigen::Vector3f& p,
                 const Eigen::Vector3f& q) {
  Eigen::Vector3d a = (p - o).cast<double>(), b = (q - o).cast<double>();
  const Eigen::Vector3d n = axis.cast<double>();
  a -= a.dot(n) * n;
  b -= b.dot(n) * n;
  return std::atan2(a.cross(b).dot(n), a.dot(b)) * 180.0 / std::numbers::pi;
}

struct BendFigures {
  double worstAngleError = 0;  // degrees, over frames (mean over the forearm's vertices)
  double worstUpperShare = 0;  // upper arm's mean motion / the forearm's, worst frame
};

BendFigures bendForearm(const test::Humanoid& h, Blending blending, bool byAffinity) {
  const synth::SynthSample& s = h.sample;
  const synth::Skeleton& skeleton = s.truth->body().skeleton();
  const int forearm = skeleton.require("forearm_r"), hand = skeleton.require("hand_r");
  const int upper = skeleton.require("upperarm_r");
  SessionSettings settings;
  settings.blending = blending;
  EditDocument doc(std::make_unique<EditSession>(h.sequence, settings));
  const int frame = 0;
  const Elbow elbow = elbowOf(s, frame, forearm);
  BoneRotate bone;
  bone.from = elbow.point;
  bone.to = elbow.point + 0.1f * elbow.axis;
  bone.angle = static_cast<float>(30.0 * std::numbers::pi / 180.0);
  const Points& c = *h.sequence.frames[frame].centers;
  float farthest = -1;
  for (int i = 0; i < c.rows(); ++i) {
    const auto [b, w] = dominantBone(s, frame, c.row(i).transpose());
    if ((b == forearm || b == hand) && w > 0.5f) bone.centers.push_back(i);
    // The far end: the hand center farthest from the elbow.
    const float d = (c.row(i).transpose() - elbow.point).norm();
    if (b == hand && d > farthest) farthest = d, bone.farCenter = i;
  }
  EXPECT_GT(bone.centers.size(), 10u);
  if (byAffinity) bone.centers.clear();
  doc.commit(doc.strokeOf(frame, bone, Brush{}, CarrySettings{}));

  BendFigures figures;
  for (int g = 0; g < h.sequence.frameCount(); ++g) {
    const Elbow e = elbowOf(s, g, forearm);
    const Points& before = h.sequence.frames[g].vertices;
    const Points after = doc.session().vertices(g);
    double angle = 0, foreMotion = 0, upperMotion = 0;
    int fore = 0, up = 0;
    for (int v = 0; v < before.rows(); ++v) {
      const Eigen::Vector3f p = before.row(v).transpose(), q = after.row(v).transpose();
      const auto [b, w] = dominantBone(s, g, p);
      if (w < 0.99f) continue;
      if (b == forearm)
        angle += turnAbout(e.point, e.axis, p, q), foreMotion += (q - p).norm(), ++fore;
      if (b == upper) upperMotion += (q - p).norm(), ++up;
    }
    EXPECT_GT(fore, 20);
    EXPECT_GT(up, 20);
    figures.worstAngleError = std::max(figures.worstAngleError, std::abs(angle / fore - 30.0));
    figures.worstUpperShare =
        std::max(figures.worstUpperShare, (upperMotion / up) / (foreMotion / fore));
  }
  return figures;
}

TEST(EditBoneTool, BendingTheForearmTurnsItAboutTheElbowInEveryFrame) {
  const test::Humanoid& h = humanoid(synth::Clip::Walk, 12, 5000, 900);
  const BendFigures dq = bendForearm(h, Blending::DualQuaternion, false);
  RecordProperty("angle_error_deg", std::to_string(dq.worstAngleError));
  RecordProperty("upper_arm_share", std::to_string(dq.worstUpperShare));
  EXPECT_LE(dq.worstAngleError, 2.0);
  EXPECT_LT(dq.worstUpperShare, 0.05);
  // Linear blending ignores the centers' turns: reported, not held to the bound.
  const BendFigures linear = bendForearm(h, Blending::Linear, false);
  RecordProperty("linear_angle_error_deg", std::to_string(linear.worstAngleError));
  RecordProperty("linear_upper_arm_share", std::to_string(linear.worstUpperShare));
  std::cout << "bone: dual-quaternion angle error " << dq.worstAngleError << "°, upper arm "
            << 100 * dq.worstUpperShare << " % of the forearm's motion; linear "
            << linear.worstAngleError << "°, " << 100 * linear.worstUpperShare << " %\n";
}

TEST(EditBoneTool, AffinityFromTheFarEndAssignsTheForearm) {
  // The wave clip bends the elbow, so the upper arm does not move rigidly with the hand.
  const test::Humanoid& h = humanoid(synth::Clip::Wave, 12, 5000, 900);
  const BendFigures f = bendForearm(h, Blending::DualQuaternion, true);
  RecordProperty("angle_error_deg", std::to_string(f.worstAngleError));
  RecordProperty("upper_arm_share", std::to_string(f.worstUpperShare));
  std::cout << "bone by affinity: angle error " << f.worstAngleError << "°, upper arm "
            << 100 * f.worstUpperShare << " %\n";
  EXPECT_LE(f.worstAngleError, 2.0);
  EXPECT_LT(f.worstUpperShare, 0.05);
}

TEST(EditBoneTool, TheLogRecordsTheBoneAndReplaysIt) {
  BoneRotate bone;
  bone.from = {0.1f, 0.2f, 0.3f};
  bone.to = {0.1f, 0.2f, 0.7f};
  bone.angle = 0.3f;
  bone.centers = {4, 9, 2};
  Stroke s;
  s.operation = bone;
  const Stroke back = strokeFromJson(nlohmann::json::parse(toJson(s).dump()));
  const auto& b = std::get<BoneRotate>(back.operation);
  EXPECT_EQ(b.from, bone.from);
  EXPECT_EQ(b.to, bone.to);
  EXPECT_EQ(b.angle, bone.angle);
  EXPECT_EQ(b.centers, bone.centers);
  EXPECT_EQ(b.farCenter, -1);
}

}  // namespace
}  // namespace tvm
