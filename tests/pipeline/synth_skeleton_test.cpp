// Forward kinematics and clips of the sample humanoid against closed forms.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "enum_names_checks.h"
#include "pipeline/model/error.h"
#include "pipeline/synth/clips.h"

namespace tvm::synth {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<Eigen::Matrix3d> identity(const Skeleton& s) {
  return std::vector<Eigen::Matrix3d>(s.boneCount(), Eigen::Matrix3d::Identity());
}

TEST(SynthSkeleton, HumanoidHasTheNamedBonesParentsFirst) {
  const Skeleton s = Skeleton::humanoid();
  EXPECT_EQ(s.boneCount(), 16);
  for (const char* name :
       {"pelvis", "spine", "neck", "head", "upperarm_l", "forearm_l", "hand_l", "upperarm_r",
        "forearm_r", "hand_r", "thigh_l", "shin_l", "foot_l", "thigh_r", "shin_r", "foot_r"})
    EXPECT_GE(s.find(name), 0) << name;
  EXPECT_EQ(s.find("tail"), -1);
  EXPECT_THROW(s.require("tail"), Error);
  EXPECT_EQ(s.bone(0).parent, -1);
  for (int b = 1; b < s.boneCount(); ++b) {
    EXPECT_LT(s.bone(b).parent, b);
    EXPECT_GT(s.bone(b).length(), 0.05f);
  }
  EXPECT_EQ(s.bone(s.require("forearm_l")).parent, s.require("upperarm_l"));
}

TEST(SynthSkeleton, RotatingOneBoneMovesItsPointsByTheClosedForm) {
  const Skeleton s = Skeleton::humanoid();
  std::vector<Eigen::Matrix3d> local = identity(s);
  const int shin = s.require("shin_l"), foot = s.require("foot_l"), thigh = s.require("thigh_l");
  // Knee bent 90° about x: a point 0.2 below the knee goes 0.2 behind it.
  local[shin] = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Vector3d offset(0.01, 0.02, 0.03);
  const Pose pose = s.forwardKinematics(local, offset);
  const Eigen::Vector3f knee = s.bone(shin).joint;
  const Eigen::Vector3f below = knee + Eigen::Vector3f(0, -0.2f, 0);
  const Eigen::Vector3f expected = knee + Eigen::Vector3f(0, 0, -0.2f) + offset.cast<float>();
  EXPECT_LT((apply(pose[shin], below) - expected).norm(), 1e-6f);
  // The child follows rigidly, the parent only translates.
  EXPECT_LT((apply(pose[foot], below) - expected).norm(), 1e-6f);
  EXPECT_TRUE(pose[thigh].rotation.isIdentity(1e-7f));
  EXPECT_LT((pose[thigh].translation - offset.cast<float>()).norm(), 1e-7f);
  // The joint itself stays where the parent puts it.
  EXPECT_LT((apply(pose[shin], knee) - apply(pose[thigh], knee)).norm(), 1e-6f);
}

TEST(SynthSkeleton, ChainedRotationsCompose) {
  const Skeleton s = Skeleton::humanoid();
  std::vector<Eigen::Matrix3d> local = identity(s);
  const int upper = s.require("upperarm_l"), fore = s.require("forearm_l");
  const Eigen::Matrix3d a = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
  const Eigen::Matrix3d b = Eigen::AngleAxisd(-0.7, Eigen::Vector3d::UnitX()).matrix();
  local[upper] = a;
  local[fore] = b;
  const Pose pose = s.forwardKinematics(local, Eigen::Vector3d::Zero());
  const Eigen::Vector3d ju = s.bone(upper).joint.cast<double>();
  const Eigen::Vector3d jf = s.bone(fore).joint.cast<double>();
  const Eigen::Vector3d p = s.bone(fore).tail.cast<double>();
  const Eigen::Vector3d q = b * (p - jf) + jf;         // about the elbow first
  const Eigen::Vector3d expected = a * (q - ju) + ju;  // then the shoulder
  EXPECT_LT((apply(pose[fore], p.cast<float>()).cast<double>() - expected).norm(), 1e-6);
  EXPECT_LT((pose[fore].rotation.cast<double>() - a * b).norm(), 1e-6);
}

TEST(SynthSkeleton, RelativeTransformMapsFrameToFrame) {
  RigidTransform a, b;
  a.rotation = Eigen::AngleAxisf(0.4f, Eigen::Vector3f::UnitY()).matrix();
  a.translation = {1, 2, 3};
  b.rotation = Eigen::AngleAxisf(-1.1f, Eigen::Vector3f(1, 1, 0).normalized()).matrix();
  b.translation = {-1, 0, 2};
  const Eigen::Vector3f rest(0.3f, -0.2f, 0.9f);
  EXPECT_LT((apply(relative(a, b), apply(a, rest)) - apply(b, rest)).norm(), 1e-5f);
}

TEST(SynthClips, NamesRoundTrip) {
  for (Clip c : {Clip::Idle, Clip::Squat, Clip::Wave, Clip::Walk, Clip::Touch})
    EXPECT_EQ(parseClip(clipName(c)), c);
  EXPECT_FALSE(parseClip("dance").has_value());
  test::expectEnumNames(clipNames(), "clip",
                        {{Clip::Idle, "idle"},
                         {Clip::Squat, "squat"},
                         {Clip::Wave, "wave"},
                         {Clip::Walk, "walk"},
                         {Clip::Touch, "touch"}});
}

TEST(SynthClips, EveryPoseIsGroundedAndRigid) {
  const Humanoid body;
  const Skeleton& s = body.skeleton();
  EXPECT_NEAR(lowestPoint(body, s.restPose()), 0.f, 1e-6f);
  for (Clip c : {Clip::Idle, Clip::Squat, Clip::Wave, Clip::Walk, Clip::Touch}) {
    const std::vector<Pose> poses = clipPoses(body, c, 13);
    ASSERT_EQ(poses.size(), 13u);
    for (const Pose& pose : poses) {
      EXPECT_NEAR(lowestPoint(body, pose), 0.f, 1e-5f) << clipName(c);
      for (const RigidTransform& t : pose) {
        EXPECT_TRUE((t.rotation * t.rotation.transpose()).isIdentity(1e-5f));
        EXPECT_NEAR(t.rotation.determinant(), 1.f, 1e-5f);
      }
    }
  }
}

TEST(SynthClips, FeetStayPutExceptWhenWalkingForward) {
  const Humanoid body;
  const Skeleton& s = body.skeleton();
  const int l = s.require("foot_l"), r = s.require("foot_r");
  auto ankles = [&](const Pose& p) {
    return Eigen::Vector3f(0.5f * (apply(p[l], s.bone(l).joint) + apply(p[r], s.bone(r).joint)));
  };
  const Eigen::Vector3f rest = ankles(s.restPose());
  for (Clip c : {Clip::Idle, Clip::Squat, Clip::Wave, Clip::Touch})
    for (const Pose& p : clipPoses(body, c, 9)) {
      EXPECT_NEAR(ankles(p).x(), rest.x(), 1e-5f);
      EXPECT_NEAR(ankles(p).z(), rest.z(), 1e-5f);
    }
  const std::vector<Pose> walk = clipPoses(body, Clip::Walk, 9);
  EXPECT_GT(ankles(walk.back()).z() - ankles(walk.front()).z(), 2.0f);
  // A squat lowers the pelvis; the wave lifts the right hand above the head.
  const Pose squat = clipPose(body, Clip::Squat, 0.25);
  EXPECT_LT(squat[0].translation.y() + s.bone(0).joint.y(), 0.85f);
  const Pose wave = clipPose(body, Clip::Wave, 0.5);
  const int hand = s.require("hand_r");
  EXPECT_GT(apply(wave[hand], s.bone(hand).tail).y(), 1.6f);
}

}  // namespace
}  // namespace tvm::synth
