// Drift from true trajectories against closed forms: a surface moved rigidly carries every
// point by that motion (inside points too), so carried centers equal the moved ones; a
// surface whose two parts move differently carries each center with its nearest part; the
// drift and loop-closure figures against direct sums.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "pipeline/model/error.h"
#include "pipeline/quality/truth_drift.h"
#include "track_test_helpers.h"

namespace tvm {
namespace {

Mesh moved(const Mesh& mesh, const Eigen::Matrix3f& rotation, const Eigen::Vector3f& offset) {
  Mesh out = mesh;
  out.vertices = (mesh.vertices * rotation.transpose()).rowwise() + offset.transpose();
  return out;
}

TEST(QualityTruthDrift, ARigidlyMovedSurfaceCarriesInsidePointsRigidly) {
  const Mesh torus = test::torusMesh(1.0, 0.4, 24, 12);
  std::vector<Mesh> surfaces{torus};
  std::vector<Eigen::Matrix3f> turns{Eigen::Matrix3f::Identity()};
  std::vector<Eigen::Vector3f> shifts{Eigen::Vector3f::Zero()};
  for (int f = 1; f < 4; ++f) {
    turns.push_back(Eigen::AngleAxisf(0.3f * f, Eigen::Vector3f(1, 1, 0).normalized()).matrix());
    shifts.push_back(Eigen::Vector3f(0.2f * f, -0.1f * f, 0.05f));
    surfaces.push_back(moved(torus, turns.back(), shifts.back()));
  }
  // Points on the tube's core circle and between it and the surface.
  Points centers(8, 3);
  for (int i = 0; i < 8; ++i) {
    const float a = 0.785f * i, r = 1.0f + 0.1f * (i % 3);
    centers.row(i) << r * std::cos(a), r * std::sin(a), 0.05f * (i % 2);
  }
  const std::vector<Points> carried = carryBySurface(centers, surfaces);
  ASSERT_EQ(carried.size(), 4u);
  for (int f = 0; f < 4; ++f) {
    const Points expected = (centers * turns[f].transpose()).rowwise() + shifts[f].transpose();
    EXPECT_LT((carried[f] - expected).cwiseAbs().maxCoeff(), 1e-4f) << "frame " << f;
  }
}

TEST(QualityTruthDrift, EachCenterFollowsThePartItsNearestVertexBelongsTo) {
  // Two tori side by side; the second one moves away, the first stays.
  const Mesh a = test::torusMesh(1.0, 0.4, 16, 8, false);
  const Mesh b = moved(a, Eigen::Matrix3f::Identity(), Eigen::Vector3f(2.9f, 0, 0));
  Mesh both;
  both.vertices.resize(a.vertices.rows() * 2, 3);
  both.vertices << a.vertices, b.vertices;
  both.triangles.resize(a.triangles.rows() * 2, 3);
  both.triangles << a.triangles, (b.triangles.array() + static_cast<int>(a.vertices.rows()));
  Mesh later = both;
  later.vertices.bottomRows(b.vertices.rows()).rowwise() += Eigen::RowVector3f(0, 0, 1);
  Points centers(2, 3);
  centers << 1.3f, 0, 0,  // in the first torus's tube, 0.15 from the gap's middle
      1.6f, 0, 0;         // in the second's
  const std::vector<Points> carried = carryBySurface(centers, {both, later});
  EXPECT_LT((carried[1].row(0) - centers.row(0)).norm(), 1e-5f);
  EXPECT_LT((carried[1].row(1) - (centers.row(1) + Eigen::RowVector3f(0, 0, 1))).norm(), 1e-5f);
}

TEST(QualityTruthDrift, DriftAndLoopClosureAreTheDirectSums) {
  Points truth0(3, 3), truth1(3, 3), tracked0(3, 3), tracked1(3, 3);
  truth0 << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  truth1 = truth0.array() + 1.0f;
  tracked0 = truth0;
  tracked1 = truth1;
  tracked1(0, 0) += 3.0f;  // 3 off
  tracked1(2, 2) += 4.0f;  // 4 off
  const TruthDrift d = measureTruthDrift({tracked0, tracked1}, {truth0, truth1});
  ASSERT_EQ(d.rms.size(), 2u);
  EXPECT_DOUBLE_EQ(d.rms[0], 0.0);
  EXPECT_NEAR(d.rms[1], std::sqrt((9.0 + 16.0) / 3.0), 1e-12);
  EXPECT_DOUBLE_EQ(d.worst[1], 4.0);
  EXPECT_EQ(d.worstFrame, 1);
  EXPECT_DOUBLE_EQ(d.centerWorst[0], 3.0);
  EXPECT_DOUBLE_EQ(d.centerWorst[1], 0.0);

  const LoopClosure loop = loopClosure(tracked0, tracked1);
  const double expected = std::sqrt((18.0 + 3.0 + 27.0) / 3.0);  // rows (4,1,1), (1,1,1), (1,1,5)
  EXPECT_NEAR(loop.rms, expected, 1e-6);
  EXPECT_THROW(measureTruthDrift({tracked0}, {truth0, truth1}), Error);
  EXPECT_THROW(loopClosure(tracked0, Points(2, 3)), Error);
}

}  // namespace
}  // namespace tvm
