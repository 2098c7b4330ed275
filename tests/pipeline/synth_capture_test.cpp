// `tvm synth --capture`'s pieces against brute-force counts and the geometry they promise:
// each defect in the amount asked for, the ball touching the hand exactly while held, its
// ground truth matching its mesh, centers shared between body and ball by volume, and the
// same options giving the same bytes.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "pipeline/synth/ball_motion.h"
#include "pipeline/synth/ground_truth_file.h"
#include "pipeline/track/voxelizer.h"
#include "support/test_paths.h"
#include "synth/capture_preset.h"
#include "synth/humanoid_generator.h"
#include "synth_test_helpers.h"

namespace tvm::synth {
namespace {

using helpers::componentOf;
using helpers::folderBytes;
using helpers::topology;

SynthOptions small(Clip clip, int frames, int vertices) {
  SynthOptions o;
  o.clip = clip;
  o.frames = frames;
  o.vertices = vertices;
  return o;
}

Eigen::Vector3f centroid(const Mesh& m, Eigen::Index t) {
  return (m.vertices.row(m.triangles(t, 0)) + m.vertices.row(m.triangles(t, 1)) +
          m.vertices.row(m.triangles(t, 2)))
             .transpose() /
         3.f;
}

Eigen::Vector3f normal(const Mesh& m, Eigen::Index t) {
  const Eigen::Vector3f a = m.vertices.row(m.triangles(t, 0)).transpose();
  return (m.vertices.row(m.triangles(t, 1)).transpose() - a)
      .cross(m.vertices.row(m.triangles(t, 2)).transpose() - a)
      .normalized();
}

// Midpoints of the edges with one triangle.
std::vector<Eigen::Vector3f> boundaryMidpoints(const Mesh& m) {
  std::map<std::pair<int, int>, int> edges;
  for (Eigen::Index t = 0; t < m.triangles.rows(); ++t)
    for (int c = 0; c < 3; ++c) {
      const int a = m.triangles(t, c), b = m.triangles(t, (c + 1) % 3);
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
  std::vector<Eigen::Vector3f> out;
  for (const auto& [e, count] : edges)
    if (count == 1)
      out.push_back(0.5f * (m.vertices.row(e.first) + m.vertices.row(e.second)).transpose());
  return out;
}

TEST(SynthCapture, ArtifactsComeInTheCountsAskedForAndLeaveTheSurfaceAlone) {
  SynthOptions cut = small(Clip::Walk, 3, 4000);
  cut.defects.openFloor = true;  // boundary edges, so an odd degenerate count is exact
  cut.defects.noise = 0.002f;
  SynthOptions full = cut;
  full.defects.debris = 7;  // 4 closed, 3 open (5 boundary edges each)
  full.defects.nonManifoldEdges = 3;
  full.defects.degenerateTriangles = 5;
  const SynthSample a = synthesize(cut), b = synthesize(full);
  for (int f = 0; f < 3; ++f) {
    const helpers::Topology t0 = topology(a.meshes[f]), t = topology(b.meshes[f]);
    EXPECT_EQ(t0.nonManifoldEdges, 0) << f;
    EXPECT_EQ(t0.degenerateTriangles, 0) << f;
    EXPECT_EQ(t.components, t0.components + 7) << f;
    EXPECT_EQ(t.nonManifoldEdges, 3) << f;
    EXPECT_EQ(t.degenerateTriangles, 5) << f;
    // Open debris, and the one boundary edge the odd sliver splits in two.
    EXPECT_EQ(t.boundaryEdges, t0.boundaryEdges + 3 * 5 + 1) << f;
    // The surface's vertices come first, unchanged (the noise is applied before).
    const Eigen::Index nv = a.meshes[f].vertices.rows();
    ASSERT_GT(b.meshes[f].vertices.rows(), nv);
    EXPECT_TRUE(b.meshes[f].vertices.topRows(nv) == a.meshes[f].vertices) << f;
    // Debris: tiny and floating clear of the scene.
    const std::vector<int> root = componentOf(b.meshes[f]);
    const std::set<int> surface(root.begin(), root.begin() + nv);
    std::map<int, std::vector<Eigen::Index>> pieces;
    for (Eigen::Index v = nv; v < b.meshes[f].vertices.rows(); ++v)
      if (!surface.count(root[v])) pieces[root[v]].push_back(v);  // not a flap's or sliver's
    int debris = 0;
    for (const auto& [r, vertices] : pieces) {
      ++debris;
      for (Eigen::Index v : vertices)
        EXPECT_GT(b.truth->signedDistance(f, b.meshes[f].vertices.row(v).transpose()), b.spacing);
      EXPECT_LE(vertices.size(), 12u);
    }
    EXPECT_EQ(debris, 7) << f;
  }
}

TEST(SynthCapture, FloorAndHeadCapAreCutOpen) {
  SynthOptions o = small(Clip::Idle, 2, 4000);
  const SynthSample clean = synthesize(o);
  o.defects.openFloor = true;
  o.defects.floorHeight = 0.03f;
  o.defects.headCap = 0.06f;
  const SynthSample cut = synthesize(o);
  for (int f = 0; f < 2; ++f) {
    const Mesh& m = cut.meshes[f];
    // The top of the head from the clean surface: its highest vertex.
    const float top = clean.meshes[f].vertices.col(1).maxCoeff();
    for (Eigen::Index t = 0; t < m.triangles.rows(); ++t) {
      const Eigen::Vector3f c = centroid(m, t);
      EXPECT_GE(c.y(), 0.03f);
      // Nothing else reaches as high as the head (the highest vertex is at most half a
      // spacing below the true top).
      EXPECT_LE(c.y(), top - 0.06f + 0.5f * cut.spacing);
    }
    int capEdges = 0, floorEdges = 0;
    for (const Eigen::Vector3f& p : boundaryMidpoints(m)) {
      capEdges += p.y() > top - 0.06f - 2 * cut.spacing;
      floorEdges += p.y() < 0.03f + 2 * cut.spacing;
    }
    // A loop around the head ~0.1 across and one around each sole.
    EXPECT_GT(capEdges, 8) << f;
    EXPECT_GT(floorEdges, 16) << f;
    EXPECT_EQ(capEdges + floorEdges, long(boundaryMidpoints(m).size())) << f;
  }
}

TEST(SynthCapture, OcclusionOpensSurfaceThatFacesAnotherPart) {
  // Standing still, the inner sides of the thighs face each other ~6 cm apart: a camera
  // around the subject cannot see them; the chest is in the open.
  SynthOptions o = small(Clip::Idle, 1, 6000);
  const SynthSample clean = synthesize(o);
  o.defects.occlusion = 0.07f;
  const SynthSample cut = synthesize(o);
  auto count = [](const Mesh& m, auto&& inRegion) {
    int n = 0;
    for (Eigen::Index t = 0; t < m.triangles.rows(); ++t)
      n += inRegion(centroid(m, t), normal(m, t));
    return n;
  };
  auto innerThigh = [](const Eigen::Vector3f& c, const Eigen::Vector3f& n) {
    return c.y() > 0.6f && c.y() < 0.8f && std::abs(c.x()) < 0.09f &&
           -n.x() * std::copysign(1.f, c.x()) > 0.9f;  // straight at the other thigh
  };
  auto chest = [](const Eigen::Vector3f& c, const Eigen::Vector3f& n) {
    return c.y() > 1.2f && c.y() < 1.35f && std::abs(c.x()) < 0.1f && n.z() > 0.8f;
  };
  const int innerBefore = count(clean.meshes[0], innerThigh);
  const int chestBefore = count(clean.meshes[0], chest);
  ASSERT_GT(innerBefore, 30);
  ASSERT_GT(chestBefore, 30);
  EXPECT_LT(count(cut.meshes[0], innerThigh), 0.2 * innerBefore);
  EXPECT_EQ(count(cut.meshes[0], chest), chestBefore);
  EXPECT_GT(topology(cut.meshes[0]).boundaryEdges, 100);
}

// Per frame: whether some ball vertex shares a component with the body, and the least
// distance from a right-hand vertex to the ball's sphere (ball and body vertices told apart
// by which true surface is nearer).
struct Contact {
  bool merged = false;
  float handGap = std::numeric_limits<float>::max();
  float bodyGap = std::numeric_limits<float>::max();
};

Contact contact(const SynthSample& s, int f) {
  const Mesh& m = s.meshes[f];
  const Prop& prop = *s.truth->prop();
  const Eigen::Vector3f c = prop.center(f);
  const int hand = s.truth->body().skeleton().require("hand_r");
  const std::vector<int> root = componentOf(m);
  std::set<int> ballRoots, bodyRoots;
  Contact out;
  std::vector<float> bones;
  for (Eigen::Index v = 0; v < m.vertices.rows(); ++v) {
    const Eigen::Vector3f p = m.vertices.row(v).transpose();
    const float ball = (p - c).norm() - prop.radius;
    const float body = s.truth->posed(f).signedDistance(p);
    if (std::abs(ball) < std::abs(body)) {
      ballRoots.insert(root[v]);
      continue;
    }
    bodyRoots.insert(root[v]);
    out.bodyGap = std::min(out.bodyGap, ball);
    s.truth->posed(f).boneDistances(p, bones);
    if (std::min_element(bones.begin(), bones.end()) - bones.begin() == hand)
      out.handGap = std::min(out.handGap, ball);
  }
  for (int r : ballRoots)
    out.merged |= bodyRoots.count(r) > 0;
  return out;
}

TEST(SynthCapture, BallTouchesTheHandWhileHeldAndIsFreeOtherwise) {
  SynthOptions o = small(Clip::Walk, 12, 4000);
  o.ball = true;
  const SynthSample s = synthesize(o);
  const Prop& prop = *s.truth->prop();
  ASSERT_EQ(prop.frameCount(), 12);
  int held = 0, free = 0;
  for (int f = 0; f < 12; ++f) {
    const double phase = f / 11.0;
    EXPECT_EQ(bool(prop.held[f]), phase <= 0.3 || phase >= 0.65) << f;
    const Contact k = contact(s, f);
    if (prop.held[f]) {
      ++held;
      EXPECT_TRUE(k.merged) << "frame " << f << ": the held ball is its own piece";
      EXPECT_LT(k.handGap, s.spacing) << f;
    } else if (phase > 0.38 && phase < 0.57) {  // clearly between release and catch
      ++free;
      EXPECT_FALSE(k.merged) << "frame " << f << ": the free ball touches the body";
      EXPECT_GT(k.bodyGap, 2 * s.spacing) << f;
    }
    // Never below the floor.
    EXPECT_GE(prop.center(f).y(), prop.radius - 1e-4f) << f;
  }
  EXPECT_EQ(held, 8);
  EXPECT_EQ(free, 2);
}

TEST(SynthCapture, TheFreeBallClearsTheBodyInEveryClip) {
  // The deepest the body reaches into the ball's surface (sampled on a Fibonacci sphere):
  // the sink into the palm while held, nothing while free.
  for (Clip clip : {Clip::Idle, Clip::Squat, Clip::Wave, Clip::Walk, Clip::Touch}) {
    auto body = std::make_shared<const Humanoid>();
    const int n = 41;
    const BallMotion motion;
    const GroundTruth t(body, clipPoses(*body, clip, n), dribbledBall(*body, clip, n, motion));
    const Prop& p = *t.prop();
    float held = std::numeric_limits<float>::max(), free = held;
    for (int f = 0; f < n; ++f) {
      float deepest = std::numeric_limits<float>::max();
      for (int i = 0; i < 400; ++i) {
        const float z = -1 + 2 * (i + 0.5f) / 400, a = 2.39996f * i, r = std::sqrt(1 - z * z);
        const Eigen::Vector3f q =
            p.center(f) + p.radius * Eigen::Vector3f(r * std::cos(a), z, r * std::sin(a));
        deepest = std::min(deepest, t.posed(f).signedDistance(q));
      }
      float& worst = p.held[f] ? held : free;
      worst = std::min(worst, deepest);
    }
    EXPECT_NEAR(held, -motion.sink, 0.003f) << clipName(clip);
    EXPECT_GT(free, 0.005f) << clipName(clip);
  }
}

TEST(SynthCapture, BallGroundTruthMatchesItsMeshAndTheHand) {
  test::ScratchDir dir;
  SynthOptions o = small(Clip::Walk, 12, 5000);
  o.ball = true;
  const SynthSample s = synthesize(o);
  writeSample(s, dir / "ball", false);
  const GroundTruth read = readGroundTruth(dir / "ball");
  ASSERT_NE(read.prop(), nullptr);
  const Prop& prop = *s.truth->prop();
  for (int f = 0; f < 12; ++f) {
    EXPECT_TRUE(read.prop()->poses[f].rotation == prop.poses[f].rotation) << f;
    EXPECT_TRUE(read.prop()->poses[f].translation == prop.poses[f].translation) << f;
    EXPECT_EQ(read.prop()->held[f], prop.held[f]) << f;
  }
  // While free the ball is its own component: its vertices' centroid is the recorded center.
  for (int f : {5, 6}) {
    ASSERT_FALSE(prop.held[f]);
    const Mesh& m = s.meshes[f];
    const std::vector<int> root = componentOf(m);
    const Eigen::Vector3f c = prop.center(f);
    Eigen::Index nearest = 0;
    for (Eigen::Index v = 0; v < m.vertices.rows(); ++v)
      if ((m.vertices.row(v).transpose() - c).norm() <
          (m.vertices.row(nearest).transpose() - c).norm())
        nearest = v;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int n = 0;
    for (Eigen::Index v = 0; v < m.vertices.rows(); ++v)
      if (root[v] == root[nearest]) sum += m.vertices.row(v).cast<double>().transpose(), ++n;
    EXPECT_LT((sum / n - c.cast<double>()).norm(), 0.15 * s.spacing) << f;
    // The read ground truth carries the ball's surface onto the next free frame's ball.
    for (Eigen::Index v = 0; v < m.vertices.rows(); v += 7)
      if (root[v] == root[nearest]) {
        const Eigen::Vector3f q = mapPoint(read, f, f + 1, m.vertices.row(v).transpose());
        EXPECT_NEAR((q - prop.center(f + 1)).norm(), (m.vertices.row(v).transpose() - c).norm(),
                    1e-4f);
      }
  }
  // While held it moves rigidly with the right hand.
  const int hand = s.truth->body().skeleton().require("hand_r");
  for (auto [a, b] : {std::pair{0, 3}, std::pair{8, 11}}) {
    const RigidTransform ball = relative(prop.poses[a], prop.poses[b]);
    const RigidTransform palm = relative(s.truth->pose(a)[hand], s.truth->pose(b)[hand]);
    EXPECT_LT((ball.rotation - palm.rotation).norm(), 1e-5f) << a << "→" << b;
    EXPECT_LT((ball.translation - palm.translation).norm(), 1e-5f) << a << "→" << b;
  }
}

TEST(SynthCapture, CentersAreSharedByVolumeAndFollowTheirBody) {
  SynthOptions o = small(Clip::Walk, 6, 2000);
  o.ball = true;
  o.centers = 300;
  const SynthSample s = synthesize(o);
  const Prop& prop = *s.truth->prop();
  // The body's rest volume by counting 1.5 cm voxels.
  const float h = 0.015f;
  long inside = 0;
  for (float x = -0.45f; x < 0.45f; x += h)
    for (float y = 0.f; y < 1.8f; y += h)
      for (float z = -0.2f; z < 0.35f; z += h)
        inside += s.truth->posed(kRestFrame).signedDistance({x, y, z}) < 0;
  const double body = inside * double(h) * h * h;
  const double ball = 4.0 / 3.0 * 3.14159265 * std::pow(prop.radius, 3);
  int onBall = 0;
  for (Eigen::Index i = 0; i < 300; ++i) {
    const Eigen::Vector3f rest = s.restCenters.row(i).transpose();
    if (prop.signedDistance(kRestFrame, rest) >= 0) {
      for (int f = 0; f < 6; ++f)
        EXPECT_LT(s.truth->posed(f).signedDistance(s.centers[f].row(i).transpose()), 0) << i;
      continue;
    }
    ++onBall;
    for (int f = 0; f < 6; ++f) {
      const Eigen::Vector3f expected = apply(prop.poses[f], rest);
      EXPECT_LT((s.centers[f].row(i).transpose() - expected).norm(), 1e-5f) << i << " " << f;
    }
  }
  const double share = ball / (ball + body);
  std::printf("[ centers ] %d of 300 on the ball; its volume share %.3f\n", onBall, share);
  EXPECT_NEAR(onBall / 300.0, share, 0.25 * share);
}

TEST(SynthCapture, TheTrackersVoxelizerReadsACaptureFrame) {
  SynthOptions o = withCapture(small(Clip::Idle, 3, 4000));
  const SynthSample s = synthesize(o);
  for (int f : {0, 1}) {  // the ball held, and free
    const Mesh& m = s.meshes[f];
    const GridSpec spec = gridSpecForMesh(m, 96);
    const VoxelGrid grid = voxelizeMesh(m, spec, InsideTest::Automatic);
    long both = 0, either = 0;
    for (int k = 0; k < spec.dims.z(); ++k)
      for (int j = 0; j < spec.dims.y(); ++j)
        for (int i = 0; i < spec.dims.x(); ++i) {
          const bool truth =
              s.truth->signedDistance(f, spec.voxelCenter(i, j, k).cast<float>()) < 0;
          const bool got = grid.inside(i, j, k);
          both += truth && got;
          either += truth || got;
        }
    // Holes and the cuts make the winding number guess near them; debris adds specks.
    std::printf("[ voxelized ] frame %d: inside agrees with the scene on %.3f (IoU)\n", f,
                double(both) / either);
    EXPECT_GT(double(both) / either, 0.85) << f;
  }
}

TEST(SynthCapture, SameOptionsGiveTheSameBytesWhateverTheThreads) {
  test::ScratchDir dir;
  SynthOptions o = withCapture(small(Clip::Walk, 3, 3000));
  o.centers = 60;
  o.seed = 5;
  writeSample(synthesize(o), dir / "a", false);
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    writeSample(synthesize(o), dir / "b", false);
  }
  const auto a = folderBytes(dir / "a"), b = folderBytes(dir / "b");
  ASSERT_EQ(a.size(), 3u * 2 + 4);  // meshes, centers, settings, bones, prop, synth
  EXPECT_TRUE(a.count("ground_truth/prop.json"));
  for (const auto& [name, content] : a)
    EXPECT_TRUE(content == b.at(name)) << name;
  o.seed = 6;
  const SynthSample other = synthesize(o);
  writeSample(other, dir / "c", false);
  EXPECT_NE(a.at("meshes/mesh_0001.obj"), folderBytes(dir / "c").at("meshes/mesh_0001.obj"));
}

}  // namespace
}  // namespace tvm::synth
