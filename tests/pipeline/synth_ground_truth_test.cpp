// The ground-truth mapping and the perfectly tracked centers, against closed forms.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "pipeline/model/error.h"
#include "pipeline/synth/centers_sampling.h"
#include "pipeline/synth/clips.h"
#include "pipeline/synth/ground_truth_file.h"

namespace tvm::synth {
namespace {

GroundTruth truthFor(Clip clip, int frames) {
  auto body = std::make_shared<const Humanoid>();
  return GroundTruth(body, clipPoses(*body, clip, frames));
}

// Points on the body's surface near a bone's middle, found by bisection along rays.
Points surfaceAround(const GroundTruth& t, int frame, const char* bone, int count,
                     float reach = 0.06f) {
  const Skeleton& s = t.body().skeleton();
  const int b = s.require(bone);
  const PosedHumanoid& posed = t.posed(frame);
  const Eigen::Vector3f mid = apply(t.pose(frame)[b], 0.5f * (s.bone(b).joint + s.bone(b).tail));
  Points out(count, 3);
  for (int i = 0; i < count; ++i) {
    const float a = 6.2831853f * i / count, z = std::sin(3.f * a) * 0.3f;
    const Eigen::Vector3f dir = Eigen::Vector3f(std::cos(a), z, std::sin(a)).normalized();
    float lo = 0, hi = reach;  // the default stays short of the gaps to other parts
    for (int k = 0; k < 40; ++k) {
      const float m = 0.5f * (lo + hi);
      (posed.signedDistance(mid + m * dir) < 0 ? lo : hi) = m;
    }
    out.row(i) = (mid + lo * dir).transpose();
  }
  return out;
}

TEST(SynthGroundTruth, MappingAFrameToItselfIsTheIdentity) {
  const GroundTruth t = truthFor(Clip::Walk, 5);
  const Eigen::Vector3f p(0.1f, 1.0f, 0.05f);
  EXPECT_EQ(mapPoint(t, 2, 2, p), p);
  EXPECT_EQ(mapPoint(t, kRestFrame, kRestFrame, p), p);
}

TEST(SynthGroundTruth, PointsOnARigidLimbMoveExactlyWithTheirBone) {
  const GroundTruth t = truthFor(Clip::Wave, 9);
  const int fore = t.body().skeleton().require("forearm_r");
  const Points on = surfaceAround(t, 0, "forearm_r", 24);
  const RigidTransform motion = relative(t.pose(0)[fore], t.pose(4)[fore]);
  std::vector<float> w;
  for (Eigen::Index i = 0; i < on.rows(); ++i) {
    const Eigen::Vector3f p = on.row(i).transpose();
    t.posed(0).boneWeights(p, w);
    EXPECT_FLOAT_EQ(w[fore], 1.f);
    EXPECT_LT((mapPoint(t, 0, 4, p) - apply(motion, p)).norm(), 2e-6f);
  }
}

TEST(SynthGroundTruth, WeightsArePartitionsOfUnityOverNeighbouringBones) {
  const GroundTruth t = truthFor(Clip::Touch, 11);
  const Skeleton& s = t.body().skeleton();
  std::vector<float> w;
  // On the belly under the resting hand (frame 5) the hand gets no weight: it only touches.
  const int hand = s.require("hand_r"), spine = s.require("spine");
  const Eigen::Vector3f handMiddle =
      apply(t.pose(5)[hand], 0.5f * (s.bone(hand).joint + s.bone(hand).tail));
  for (float dz : {-0.03f, -0.05f}) {
    const Eigen::Vector3f belly = handMiddle + Eigen::Vector3f(0, 0, dz);
    t.posed(5).boneWeights(belly, w);
    float sum = 0;
    for (float x : w) {
      EXPECT_GE(x, 0.f);
      sum += x;
    }
    EXPECT_NEAR(sum, 1.f, 1e-6f);
    if (w[spine] > 0.5f) {
      EXPECT_EQ(w[hand], 0.f);
    }
  }
  // At the elbow both arm bones share the weight.
  const int upper = s.require("upperarm_l"), fore = s.require("forearm_l");
  t.posed(kRestFrame).boneWeights(s.bone(fore).joint, w);
  EXPECT_GT(w[upper], 0.1f);
  EXPECT_GT(w[fore], 0.1f);
}

TEST(SynthGroundTruth, MappingThereAndBackReturnsThePoint) {
  const GroundTruth t = truthFor(Clip::Squat, 9);
  for (const char* bone : {"thigh_l", "shin_r", "spine", "head", "forearm_l"}) {
    const Points p = surfaceAround(t, 0, bone, 32, 0.2f);
    const Points there = mapPoints(t, 0, 3, p);
    const Points back = mapPoints(t, 3, 0, there);
    for (Eigen::Index i = 0; i < p.rows(); ++i)
      EXPECT_LT((back.row(i) - p.row(i)).norm(), 1e-4f) << bone << " point " << i;
  }
}

TEST(SynthGroundTruth, BatchMappingEqualsPointMapping) {
  const GroundTruth t = truthFor(Clip::Walk, 6);
  Points p(500, 3);
  for (int i = 0; i < 500; ++i)
    p.row(i) << 0.3f * std::sin(i * 0.1f), 0.1f + 1.6f * (i % 50) / 50.f, 0.2f * std::cos(i * 0.7f);
  const Points q = mapPoints(t, 1, 4, p);
  for (int i = 0; i < 500; ++i)
    EXPECT_EQ(Eigen::Vector3f(q.row(i).transpose()), mapPoint(t, 1, 4, p.row(i).transpose()));
}

TEST(SynthGroundTruth, BonesJsonRoundTripsExactly) {
  const GroundTruth t = truthFor(Clip::Touch, 4);
  const std::string text = formatBonesJson(t);
  const GroundTruth back = parseBonesJson(text, "bones.json");
  ASSERT_EQ(back.frameCount(), 4);
  for (int f = 0; f < 4; ++f)
    for (size_t b = 0; b < t.pose(f).size(); ++b) {
      EXPECT_TRUE(back.pose(f)[b].rotation == t.pose(f)[b].rotation);
      EXPECT_TRUE(back.pose(f)[b].translation == t.pose(f)[b].translation);
    }
  EXPECT_EQ(formatBonesJson(back), text);
  EXPECT_THROW(parseBonesJson("{}", "x.json"), Error);
  EXPECT_THROW(parseBonesJson("not json", "x.json"), Error);
}

TEST(SynthCenters, SeededUniformAndInside) {
  const GroundTruth t = truthFor(Clip::Walk, 5);
  CenterSampling options;
  options.count = 300;
  options.seed = 3;
  const Points a = sampleRestCenters(t, options);
  const Points b = sampleRestCenters(t, options);
  ASSERT_EQ(a.rows(), 300);
  EXPECT_TRUE(a == b);
  options.seed = 4;
  EXPECT_FALSE(sampleRestCenters(t, options) == a);
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    EXPECT_LT(t.posed(kRestFrame).signedDistance(a.row(i).transpose()), 0.f);
  // Uniform: nearest-neighbour distances (brute force) vary little.
  std::vector<float> nn(a.rows(), 1e9f);
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < a.rows(); ++j)
      if (i != j) nn[i] = std::min(nn[i], (a.row(i) - a.row(j)).norm());
  double mean = 0, var = 0;
  for (float d : nn)
    mean += d;
  mean /= nn.size();
  for (float d : nn)
    var += (d - mean) * (d - mean);
  const double cv = std::sqrt(var / nn.size()) / mean;
  EXPECT_LT(cv, 0.3) << "mean nearest-neighbour distance " << mean;
  const std::vector<Points> frames = trackCenters(t, a);
  ASSERT_EQ(frames.size(), 5u);
  for (int f = 0; f < 5; ++f)
    EXPECT_TRUE(frames[f] == mapPoints(t, kRestFrame, f, a));
}

}  // namespace
}  // namespace tvm::synth
