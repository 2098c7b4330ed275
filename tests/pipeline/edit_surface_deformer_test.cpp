// The deformer against closed forms: no edit is the identity bit for bit, a common shift
// moves every vertex by exactly that shift, a global rigid motion moves vertices rigidly.
#include <gtest/gtest.h>

#include <random>

#include "enum_names_checks.h"
#include "pipeline/edit/surface_deformer.h"

namespace tvm {
namespace {

Points randomPoints(int n, unsigned seed, float scale = 1.0f) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-scale, scale);
  Points p(n, 3);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 3; ++j)
      p(i, j) = u(rng) + 10.0f;  // away from the origin on purpose
  return p;
}

std::vector<BindingSettings> everyWeighting() {
  std::vector<BindingSettings> all;
  for (BindingWeights w : {BindingWeights::LinearDistance, BindingWeights::Softmin})
    for (int k : {1, 4, 8, 0}) {
      BindingSettings s;
      s.weights = w;
      s.neighbors = k;
      all.push_back(s);
    }
  return all;
}

TEST(EditSurfaceDeformer, ZeroEditLeavesEveryVertexBitIdentical) {
  const Points centers = randomPoints(100, 1);
  const Points vertices = randomPoints(500, 2, 1.1f);
  for (const BindingSettings& s : everyWeighting()) {
    const SurfaceBinding b = bindSurface(vertices, centers, s);
    const CenterState state = CenterState::identity(100);
    for (Blending blending : {Blending::Linear, Blending::DualQuaternion}) {
      Points out = Points::Constant(500, 3, -1.0f);
      deformVertices(vertices, b, state, centerMotions(centers, state), blending, {}, out);
      EXPECT_TRUE((out.array() == vertices.array()).all());
    }
  }
}

TEST(EditSurfaceDeformer, CommonShiftMovesEveryVertexByExactlyThatShift) {
  const Points centers = randomPoints(100, 3);
  const Points vertices = randomPoints(500, 4, 1.1f);
  const Eigen::RowVector3f t(0.123f, -4.56f, 0.0789f);
  Points expected = vertices;
  expected.rowwise() += t;
  for (const BindingSettings& s : everyWeighting()) {
    const SurfaceBinding b = bindSurface(vertices, centers, s);
    CenterState state = CenterState::identity(100);
    state.offsets.rowwise() = t;
    for (Blending blending : {Blending::Linear, Blending::DualQuaternion}) {
      Points out(500, 3);
      deformVertices(vertices, b, state, centerMotions(centers, state), blending, {}, out);
      EXPECT_TRUE((out.array() == expected.array()).all()) << toString(s.weights) << s.neighbors;
    }
  }
}

TEST(EditSurfaceDeformer, GlobalRigidMotionMovesVerticesRigidlyWithDualQuaternions) {
  const Points centers = randomPoints(100, 5);
  const Points vertices = randomPoints(500, 6, 1.1f);
  const Eigen::Quaternionf r(Eigen::AngleAxisf(2.5f, Eigen::Vector3f(1, 2, 3).normalized()));
  const Eigen::Vector3f t(0.5f, -0.25f, 1.0f);
  CenterState state = CenterState::identity(100);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3f c = centers.row(i).transpose();
    state.offsets.row(i) = (r * c + t - c).transpose();
    state.rotations[i] = r;
  }
  for (const BindingSettings& s : everyWeighting()) {
    const SurfaceBinding b = bindSurface(vertices, centers, s);
    Points out(500, 3);
    deformVertices(vertices, b, state, centerMotions(centers, state), Blending::DualQuaternion, {},
                   out);
    for (int v = 0; v < 500; ++v) {
      const Eigen::Vector3f expected = r * vertices.row(v).transpose() + t;
      // float rounding of coordinates around 10–20: a few ulps of 20 ≈ 1e-5
      EXPECT_LT((out.row(v).transpose() - expected).norm(), 2e-5f);
    }
  }
}

TEST(EditSurfaceDeformer, OnlyListedVerticesAreWrittenAndUnboundOnesNeverMove) {
  const Points centers = randomPoints(60, 7);
  const Points vertices = randomPoints(300, 8, 1.1f);
  const SurfaceBinding b = bindSurface(vertices, centers, {});
  CenterState state = CenterState::identity(60);
  state.offsets.row(17) << 1.0f, 2.0f, 3.0f;
  const auto bound = b.verticesOf(17);
  Points out = vertices;
  deformVertices(vertices, b, state, {}, Blending::Linear, bound, out);
  Points all(300, 3);
  deformVertices(vertices, b, state, {}, Blending::Linear, {}, all);
  EXPECT_TRUE((out.array() == all.array()).all());
  int moved = 0;
  for (int v = 0; v < 300; ++v)
    moved += (all.row(v).array() != vertices.row(v).array()).any();
  EXPECT_EQ(moved, static_cast<int>(bound.size()));
}

TEST(EditSurfaceDeformer, OneNamePerBlending) {
  test::expectEnumNames(
      blendingNames(), "blending",
      {{Blending::Linear, "linear"}, {Blending::DualQuaternion, "dual-quaternion"}});
}
}  // namespace
}  // namespace tvm
