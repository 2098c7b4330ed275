// Rotations estimated from a center's neighbourhood for translation strokes, against closed
// forms: a region whose centers are translated exactly as a rigid rotation would move them
// gets exactly that rotation, and its dual-quaternion surface is the rotated original; a
// pure shift gives the identity bit for bit; a brush translation turns centers about axes
// perpendicular to the translation (the rotation of the field t · w(x) is ½ ∇w × t).
#include <gtest/gtest.h>

#include <algorithm>

#include "edit_test_helpers.h"
#include "pipeline/edit/edit_session.h"
#include "pipeline/edit/neighbourhood_rotation.h"
#include "pipeline/edit/surface_binding.h"
#include "pipeline/edit/surface_deformer.h"

namespace tvm {
namespace {

using test::randomPoints;

TEST(EditNeighbourhoodRotation, RigidlyRotatedRegionGetsTheTrueRotationAndSurface) {
  const Points centers = randomPoints(300, 1, 1.0f);
  const Points vertices = randomPoints(2000, 2, 0.9f);
  const Eigen::Quaternionf truth(Eigen::AngleAxisf(0.6f, Eigen::Vector3f(1, 2, -1).normalized()));
  const Eigen::Vector3f pivot(0.3f, -0.2f, 0.1f);
  Points moved(centers.rows(), 3);
  for (int i = 0; i < centers.rows(); ++i)
    moved.row(i) = (truth * (centers.row(i).transpose() - pivot) + pivot).transpose();
  std::vector<int32_t> all(centers.rows());
  for (int i = 0; i < centers.rows(); ++i)
    all[i] = i;
  const CenterGrid grid(centers);
  const auto turns = neighbourhoodRotations(centers, grid, centers, (moved - centers).eval(), all);
  CenterState state = CenterState::identity(static_cast<int>(centers.rows()));
  state.offsets = moved - centers;
  for (size_t i = 0; i < turns.size(); ++i) {
    ASSERT_LT(turns[i].angularDistance(truth), 1e-4f) << "center " << i;
    state.rotations[i] = turns[i];
  }
  for (BindingWeights w : {BindingWeights::Published, BindingWeights::Softmin}) {
    BindingSettings s;
    s.weights = w;
    const SurfaceBinding b = bindSurface(vertices, centers, s);
    Points out(vertices.rows(), 3);
    deformVertices(vertices, b, state, centerMotions(centers, state), Blending::DualQuaternion, {},
                   out);
    for (int v = 0; v < vertices.rows(); ++v) {
      const Eigen::Vector3f expected = truth * (vertices.row(v).transpose() - pivot) + pivot;
      // Coordinates ≤ 2 and rotations within 1e-4 rad of the truth: ≤ ~3e-4 off.
      ASSERT_LT((out.row(v).transpose() - expected).norm(), 3e-4f) << "vertex " << v;
    }
  }
}

TEST(EditNeighbourhoodRotation, PureShiftIsExactlyTheIdentity) {
  const Points centers = randomPoints(100, 3, 1.0f);
  const Points shift = Points::Constant(100, 3, 0.3f);
  std::vector<int32_t> some = {0, 5, 50, 99};
  const CenterGrid grid(centers);
  for (const Eigen::Quaternionf& q : neighbourhoodRotations(centers, grid, centers, shift, some))
    EXPECT_EQ(q.coeffs(), Eigen::Quaternionf::Identity().coeffs());
}

TEST(EditNeighbourhoodRotation, BrushTranslationTurnsCentersAboutAxesPerpendicularToIt) {
  TVM_REQUIRE_SHARED(dir, "pent");
  SessionSettings settings;
  settings.blending = Blending::DualQuaternion;
  EditSession session(test::pent(), settings);
  const Eigen::Vector3f t(0.0f, 0.3f, 0.0f);
  Stroke stroke;
  stroke.frame = 0;
  stroke.operation = TranslateCenter{0, t};
  stroke.brush.falloff = Falloff::gaussianRadius(1.5);
  const EditStep step = session.commit(stroke);
  std::vector<float> along;  // |axis · t̂| of every turned center
  for (int c = 0; c < session.centerCount(); ++c) {
    const Eigen::AngleAxisf turn(session.centerState(0).rotations[c]);
    if (turn.angle() < 1e-3f) continue;
    along.push_back(std::abs(turn.axis().dot(t.normalized())));
  }
  // Exactly perpendicular for an isotropic neighbourhood (first order); pent's neighbourhoods
  // are not isotropic, which tilts the fitted axis a little (measured: median 0.04, max 0.21).
  ASSERT_GT(along.size(), 10u);
  std::sort(along.begin(), along.end());
  EXPECT_LT(along[along.size() / 2], 0.1f);
  EXPECT_LT(along.back(), 0.3f);
  // Undo restores the identity rotations bit for bit.
  session.apply(step, false);
  for (int c = 0; c < session.centerCount(); ++c)
    EXPECT_FALSE(session.centerState(0).rotated(c));
}

}  // namespace
}  // namespace tvm
