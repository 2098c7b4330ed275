// The sample generator against its own ground truth and the properties real scans have:
// same arguments give the same bytes, connectivity differs between frames, the touch clip
// changes the topology, skeleton-mapped surface points lie on the generated surfaces, and
// tracked centers stay inside the body.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

#include "pipeline/formats/sequence_loader.h"
#include "pipeline/model/error.h"
#include "pipeline/synth/ground_truth_file.h"
#include "support/test_paths.h"
#include "synth/humanoid_generator.h"
#include "synth_test_helpers.h"

namespace tvm::synth {
namespace {

namespace fs = std::filesystem;

SynthOptions small(Clip clip, int frames = 8, int vertices = 4000) {
  SynthOptions o;
  o.clip = clip;
  o.frames = frames;
  o.vertices = vertices;
  return o;
}

using helpers::bytes;
using helpers::folderBytes;
using helpers::Topology;
using helpers::topology;

TEST(SynthGenerator, SameArgumentsGiveByteIdenticalFiles) {
  test::ScratchDir dir;
  SynthOptions o = small(Clip::Walk, 6, 3000);
  o.centers = 200;
  o.seed = 7;
  o.defects.holes = 2;
  o.defects.noise = 0.002f;
  o.defects.openFloor = true;
  writeSample(synthesize(o), dir / "a", false);
  writeSample(synthesize(o), dir / "b", false);
  const auto a = folderBytes(dir / "a"), b = folderBytes(dir / "b");
  ASSERT_EQ(a.size(), 6u * 2 + 3);  // meshes, centers, settings.xml, bones.json, synth.json
  EXPECT_TRUE(a == b);
  for (const auto& [name, content] : a)
    EXPECT_EQ(content, b.at(name)) << name;
  EXPECT_TRUE(a.count("meshes/mesh_0005.obj"));
  EXPECT_TRUE(a.count("centers/mesh_0005.bin"));
  EXPECT_TRUE(a.count("ground_truth/bones.json"));
  EXPECT_TRUE(a.count("ground_truth/synth.json"));

  o.seed = 8;
  writeSample(synthesize(o), dir / "c", false);
  const auto c = folderBytes(dir / "c");
  EXPECT_NE(a.at("centers/mesh_0000.bin"), c.at("centers/mesh_0000.bin"));
  EXPECT_NE(a.at("meshes/mesh_0000.obj"), c.at("meshes/mesh_0000.obj"));  // other defects
  // Leaves no temporary folders beside the target.
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path()))
    ++entries;
  EXPECT_EQ(entries, 3);
}

TEST(SynthGenerator, ResultDoesNotDependOnTheThreadCount) {
  SynthOptions o = small(Clip::Touch, 4, 3000);
  o.centers = 150;
  const SynthSample parallel = synthesize(o);
  SynthSample serial;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    serial = synthesize(o);
  }
  for (int f = 0; f < 4; ++f) {
    EXPECT_TRUE(parallel.meshes[f].vertices == serial.meshes[f].vertices) << f;
    EXPECT_TRUE(parallel.meshes[f].triangles == serial.meshes[f].triangles) << f;
    EXPECT_TRUE(parallel.centers[f] == serial.centers[f]) << f;
  }
}

TEST(SynthGenerator, WrittenSampleLoadsWithCentersFpsAndGroundTruth) {
  test::ScratchDir dir;
  SynthOptions o = small(Clip::Squat, 5, 3000);
  o.centers = 100;
  o.fps = 24;
  const SynthSample sample = synthesize(o);
  writeSample(sample, dir / "squat", false);
  const Sequence seq = loadSequence(dir / "squat");
  ASSERT_EQ(seq.frameCount(), 5);
  EXPECT_EQ(seq.fps, 24);
  ASSERT_EQ(seq.centersPerFrame(), 100);
  for (int f = 0; f < 5; ++f) {
    EXPECT_TRUE(seq.frames[f].vertices == sample.meshes[f].vertices);
    EXPECT_TRUE(seq.frames[f].triangles == sample.meshes[f].triangles);
    EXPECT_TRUE(*seq.frames[f].centers == sample.centers[f]);
  }
  const GroundTruth truth = readGroundTruth(dir / "squat");
  ASSERT_EQ(truth.frameCount(), 5);
  for (int f = 0; f < 5; ++f)
    for (int b = 0; b < truth.body().skeleton().boneCount(); ++b) {
      EXPECT_TRUE(truth.pose(f)[b].rotation == sample.truth->pose(f)[b].rotation);
      EXPECT_TRUE(truth.pose(f)[b].translation == sample.truth->pose(f)[b].translation);
    }
}

TEST(SynthGenerator, RefusesAnExistingFolderUnlessForced) {
  test::ScratchDir dir;
  fs::create_directories(dir / "out");
  std::ofstream(dir / "out" / "keep.txt") << "x";
  const SynthSample sample = synthesize(small(Clip::Idle, 2, 1500));
  EXPECT_THROW(writeSample(sample, dir / "out", false), Error);
  EXPECT_TRUE(fs::exists(dir / "out" / "keep.txt"));
  writeSample(sample, dir / "out", true);
  EXPECT_FALSE(fs::exists(dir / "out" / "keep.txt"));
  EXPECT_TRUE(fs::exists(dir / "out" / "meshes" / "mesh_0001.obj"));
  EXPECT_THROW(writeSample(sample, dir / "missing" / "out", false), Error);
}

TEST(SynthGenerator, RejectsBadOptions) {
  SynthOptions o = small(Clip::Walk);
  o.frames = 0;
  EXPECT_THROW(synthesize(o), Error);
  o = small(Clip::Walk);
  o.vertices = 10;
  EXPECT_THROW(synthesize(o), Error);
}

TEST(SynthGenerator, ConnectivityDiffersBetweenFrames) {
  const SynthSample s = synthesize(small(Clip::Walk, 8, 4000));
  std::set<Eigen::Index> vertexCounts, triangleCounts;
  for (const Mesh& m : s.meshes) {
    vertexCounts.insert(m.vertices.rows());
    triangleCounts.insert(m.triangles.rows());
    const Topology t = topology(m);
    EXPECT_EQ(t.components, 1);
    EXPECT_EQ(t.boundaryEdges, 0);  // closed without defects
    EXPECT_GT(m.vertices.rows(), 3000);
    EXPECT_LT(m.vertices.rows(), 5500);
  }
  EXPECT_GE(vertexCounts.size(), 6u);
  EXPECT_GE(triangleCounts.size(), 6u);
}

TEST(SynthGenerator, TouchClipChangesTheTopology) {
  // The hand meets the belly mid-clip: arm and torso close a loop, so the (single) surface
  // goes from a sphere (χ = 2) to a torus (χ = 0) and back.
  const SynthSample s = synthesize(small(Clip::Touch, 11, 5000));
  std::vector<long> euler;
  for (const Mesh& m : s.meshes) {
    const Topology t = topology(m);
    EXPECT_EQ(t.components, 1);
    euler.push_back(t.euler);
  }
  EXPECT_EQ(euler.front(), 2);
  EXPECT_EQ(euler[5], 0) << "frame 5 (hand on the belly)";
  EXPECT_EQ(euler.back(), 2);
}

TEST(SynthGenerator, TouchClipSplitsTheHandOffWhenTheArmIsCut) {
  // Component count itself changes once the arm's loop is broken: with the right arm cut
  // away above the elbow (a scan that missed it), the hand and forearm are their own piece
  // while apart from the body and join it on contact.
  const SynthSample s = synthesize(small(Clip::Touch, 11, 5000));
  std::vector<int> components;
  for (int f = 0; f < 11; ++f) {
    Mesh m = s.meshes[f];
    const Pose& pose = s.truth->pose(f);
    const Skeleton& sk = s.truth->body().skeleton();
    const int upper = sk.require("upperarm_r");
    const Eigen::Vector3f a = apply(pose[upper], sk.bone(upper).joint);
    const Eigen::Vector3f b = apply(pose[upper], sk.bone(upper).tail);
    const Eigen::Vector3f mid = 0.5f * (a + b), axis = (b - a).normalized();
    // Drop triangles in a 4 cm slab across the upper arm, near its middle.
    Triangles kept(m.triangles.rows(), 3);
    Eigen::Index n = 0;
    for (Eigen::Index t = 0; t < m.triangles.rows(); ++t) {
      const Eigen::Vector3f c =
          (m.vertices.row(m.triangles(t, 0)) + m.vertices.row(m.triangles(t, 1)) +
           m.vertices.row(m.triangles(t, 2)))
              .transpose() /
          3.f;
      const float along = (c - mid).dot(axis);
      const float across = ((c - mid) - along * axis).norm();
      if (std::abs(along) < 0.02f && across < 0.09f) continue;
      kept.row(n++) = m.triangles.row(t);
    }
    m.triangles = kept.topRows(n);
    components.push_back(topology(m).components);
  }
  EXPECT_EQ(components.front(), 2);
  EXPECT_EQ(components[5], 1);
  EXPECT_EQ(components.back(), 2);
}

struct Agreement {
  double withinFraction = 0;      // |SDF| ≤ one voxel
  double notOutsideFraction = 0;  // SDF ≤ one voxel: not thrown off the body
  float maxError = 0;
  float p99 = 0;
};

// |SDF of frame b| at the frame-0 vertices mapped to frame b, in grid spacings.
Agreement agreement(const SynthSample& s, int a, int b) {
  const Points mapped = mapPoints(*s.truth, a, b, s.meshes[a].vertices);
  const PosedHumanoid& posed = s.truth->posed(b);
  std::vector<float> err(mapped.rows());
  Agreement out;
  for (Eigen::Index i = 0; i < mapped.rows(); ++i) {
    const float d = posed.signedDistance(mapped.row(i).transpose()) / s.spacing;
    out.notOutsideFraction += d <= 1.f;
    err[i] = std::abs(d);
  }
  out.notOutsideFraction /= err.size();
  out.withinFraction =
      double(std::count_if(err.begin(), err.end(), [](float e) { return e <= 1.f; })) / err.size();
  std::sort(err.begin(), err.end());
  out.maxError = err.back();
  out.p99 = err[size_t(0.99 * (err.size() - 1))];
  return out;
}

TEST(SynthGenerator, SkeletonMappedSurfacePointsLieOnTheGeneratedSurfaces) {
  for (Clip clip : {Clip::Squat, Clip::Wave, Clip::Walk, Clip::Touch, Clip::Idle}) {
    const SynthSample s = synthesize(small(clip, 9, 10000));
    double worstFraction = 1;
    float worstMax = 0;
    for (int b = 1; b < 9; ++b) {
      const Agreement g = agreement(s, 0, b);
      worstFraction = std::min(worstFraction, g.withinFraction);
      worstMax = std::max(worstMax, g.maxError);
      // The squat's hip flexion presses the fronts of the thighs into the pelvis: that
      // piece of surface is gone in frame b (self-contact), so its points land inside.
      EXPECT_GE(g.withinFraction, clip == Clip::Squat ? 0.98 : 0.99)
          << clipName(clip) << " frame 0 → " << b;
      // Nowhere does the map throw surface points off the body.
      EXPECT_GE(g.notOutsideFraction, 0.995) << clipName(clip) << " frame 0 → " << b;
    }
    std::printf(
        "[ ground truth ] %-5s h = %.4f: worst frame %.2f%% within one voxel, max %.2f voxels\n",
        std::string(clipName(clip)).c_str(), s.spacing, 100 * worstFraction, worstMax);
    // The generated vertices themselves lie on their frame's surface (flying edges'
    // linear interpolation is accurate to a fraction of a voxel).
    const Agreement self = agreement(s, 4, 4);
    EXPECT_LT(self.maxError, 0.35f);
  }
}

TEST(SynthGenerator, TrackedCentersStayInsideTheBodyInEveryFrame) {
  for (Clip clip : {Clip::Squat, Clip::Wave, Clip::Walk, Clip::Touch}) {
    SynthOptions o = small(clip, 9, 2000);
    o.centers = 1000;
    const SynthSample s = synthesize(o);
    ASSERT_EQ(s.centers.size(), 9u);
    int outside = 0;
    float worst = -1;
    for (int f = 0; f < 9; ++f) {
      ASSERT_EQ(s.centers[f].rows(), 1000);
      for (Eigen::Index i = 0; i < 1000; ++i) {
        const float d = s.truth->posed(f).signedDistance(s.centers[f].row(i).transpose());
        outside += d >= 0;
        worst = std::max(worst, d);
      }
    }
    EXPECT_EQ(outside, 0) << clipName(clip) << ": largest SDF " << worst;
  }
}

TEST(SynthGenerator, ScanDefectsOpenTheSurface) {
  SynthOptions o = small(Clip::Walk, 3, 4000);
  const SynthSample clean = synthesize(o);
  o.defects.openFloor = true;
  const SynthSample floor = synthesize(o);
  for (int f = 0; f < 3; ++f) {
    EXPECT_GT(topology(floor.meshes[f]).boundaryEdges, 0) << f;
    EXPECT_LT(floor.meshes[f].triangles.rows(), clean.meshes[f].triangles.rows());
    EXPECT_GE(floor.meshes[f].vertices.col(1).minCoeff(), 0.0f);
  }
  o.defects.openFloor = false;
  o.defects.holes = 5;
  const SynthSample holes = synthesize(o);
  for (int f = 0; f < 3; ++f) {
    EXPECT_GT(topology(holes.meshes[f]).boundaryEdges, 0);
    const long removed = long(clean.meshes[f].triangles.rows() - holes.meshes[f].triangles.rows());
    EXPECT_GT(removed, 5 * 4);
    EXPECT_LT(removed, 5 * 200);
  }
  o.defects.holes = 0;
  o.defects.noise = 0.003f;
  const SynthSample noisy = synthesize(o);
  const Points d = noisy.meshes[1].vertices - clean.meshes[1].vertices;
  EXPECT_TRUE(noisy.meshes[1].triangles == clean.meshes[1].triangles);
  const double rms = std::sqrt(d.rowwise().squaredNorm().mean());
  EXPECT_NEAR(rms, 0.003, 0.0005);
}

}  // namespace
}  // namespace tvm::synth
