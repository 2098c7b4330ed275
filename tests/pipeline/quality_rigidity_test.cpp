// Kabsch RMSD of neighbourhoods and cell-volume drift against Eigen and hand computations.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "pipeline/quality/cell_volume_drift.h"
#include "pipeline/quality/neighbourhood_rigidity.h"

namespace tvm {
namespace {

Points randomPoints(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  Points p(n, 3);
  for (Eigen::Index i = 0; i < p.size(); ++i)
    p.data()[i] = u(rng);
  return p;
}

TEST(QualityRigidity, NeighbourhoodsAreTheNearestCentersSelfFirst) {
  const Points p = randomPoints(80, 1);
  const auto hoods = nearestNeighbourhoods(p, 6);
  ASSERT_EQ(hoods.size(), 80u);
  for (int i = 0; i < 80; ++i) {
    ASSERT_EQ(hoods[i].size(), 6u);
    EXPECT_EQ(hoods[i][0], i);
    // Nobody outside the neighbourhood is nearer than its farthest member.
    double farthest = 0;
    for (int j : hoods[i])
      farthest = std::max<double>(farthest, (p.row(i) - p.row(j)).squaredNorm());
    for (int j = 0; j < 80; ++j) {
      if (std::find(hoods[i].begin(), hoods[i].end(), j) != hoods[i].end()) continue;
      EXPECT_GE((p.row(i) - p.row(j)).squaredNorm(), farthest - 1e-7);
    }
  }
}

TEST(QualityRigidity, RigidMotionHasNoResidual) {
  const Points from = randomPoints(100, 2);
  const Eigen::Matrix3f R =
      Eigen::AngleAxisf(0.8f, Eigen::Vector3f(0.3f, 1, 0.2f).normalized()).toRotationMatrix();
  const Points to = (from * R.transpose()).rowwise() + Eigen::RowVector3f(1, -2, 0.5f);
  for (double r : kabschRmsd(from, to, nearestNeighbourhoods(from, 8)))
    EXPECT_LT(r, 1e-5);
}

TEST(QualityRigidity, ResidualMatchesEigenUmeyama) {
  const Points from = randomPoints(100, 3);
  Points to = randomPoints(100, 4) * 0.05f + from;  // a rigid-ish motion plus noise
  const Eigen::Matrix3f R = Eigen::AngleAxisf(0.4f, Eigen::Vector3f::UnitY()).toRotationMatrix();
  to = to * R.transpose();
  const auto hoods = nearestNeighbourhoods(from, 10);
  const auto rmsd = kabschRmsd(from, to, hoods);
  for (int i = 0; i < 100; i += 7) {
    Eigen::Matrix3Xd a(3, hoods[i].size()), b(3, hoods[i].size());
    for (size_t k = 0; k < hoods[i].size(); ++k) {
      a.col(static_cast<Eigen::Index>(k)) = from.row(hoods[i][k]).cast<double>().transpose();
      b.col(static_cast<Eigen::Index>(k)) = to.row(hoods[i][k]).cast<double>().transpose();
    }
    const Eigen::Matrix4d T = Eigen::umeyama(a, b, false);
    const Eigen::Matrix3Xd fitted =
        (T.topLeftCorner<3, 3>() * a).colwise() + T.topRightCorner<3, 1>();
    const double expected = std::sqrt((fitted - b).squaredNorm() / static_cast<double>(a.cols()));
    EXPECT_NEAR(rmsd[i], expected, 1e-5) << i;
    EXPECT_GT(rmsd[i], 1e-3);
  }
}

TEST(QualityDrift, SharesAgainstFrameZero) {
  // Frame 1 doubles the whole volume (no drift); frame 2 moves voxels from cell 0 to cell 1.
  const std::vector<std::vector<int64_t>> counts = {{10, 30, 0}, {20, 60, 0}, {5, 35, 4}};
  const auto drift = cellVolumeDrift(counts);
  ASSERT_EQ(drift.size(), 3u);
  for (double d : drift[0])
    EXPECT_DOUBLE_EQ(d, 0.0);
  for (double d : drift[1])
    EXPECT_NEAR(d, 0.0, 1e-12);
  EXPECT_NEAR(drift[2][0], (5.0 / 44) / (10.0 / 40) - 1, 1e-12);
  EXPECT_NEAR(drift[2][1], (35.0 / 44) / (30.0 / 40) - 1, 1e-12);
  EXPECT_DOUBLE_EQ(drift[2][2], 0.0);  // no frame-0 share to compare with
}

}  // namespace
}  // namespace tvm
