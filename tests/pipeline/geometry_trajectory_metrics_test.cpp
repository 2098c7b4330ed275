// PCA compactness and irregularity of trajectories against closed forms and brute force.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <cmath>
#include <random>

#include "pipeline/geometry/trajectory_metrics.h"
#include "pipeline/model/error.h"

namespace tvm {
namespace {

// Trajectories X = 1 μᵀ + U diag(s) Vᵀ with U's columns orthonormal and orthogonal to 1:
// centred, the covariance has exactly the eigenvalues s_k².
std::vector<Points> lowRankTrajectories(int K, int F, const std::vector<double>& s) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  const int r = static_cast<int>(s.size());
  Eigen::MatrixXd a(K, r + 1), b(3 * F, r);
  a.col(0).setOnes();
  for (int i = 0; i < K; ++i)
    for (int k = 1; k <= r; ++k)
      a(i, k) = n(rng);
  for (int i = 0; i < 3 * F; ++i)
    for (int k = 0; k < r; ++k)
      b(i, k) = n(rng);
  const Eigen::MatrixXd U =
      Eigen::HouseholderQR<Eigen::MatrixXd>(a).householderQ() * Eigen::MatrixXd::Identity(K, r + 1);
  const Eigen::MatrixXd V =
      Eigen::HouseholderQR<Eigen::MatrixXd>(b).householderQ() * Eigen::MatrixXd::Identity(3 * F, r);
  Eigen::MatrixXd X =
      U.rightCols(r) * Eigen::VectorXd::Map(s.data(), r).asDiagonal() * V.transpose();
  for (int c = 0; c < 3 * F; ++c)
    X.col(c).array() += 0.3 * c;  // a common motion: removed with the mean
  std::vector<Points> frames(static_cast<size_t>(F));
  for (int f = 0; f < F; ++f)
    frames[f] = X.middleCols(3 * f, 3).cast<float>();
  return frames;
}

TEST(GeometryTrajectoryMetrics, PcaCompactnessOfAKnownSpectrum) {
  const std::vector<double> s = {4.0, 2.0, 1.0, 0.5};
  const double total = 16 + 4 + 1 + 0.25;
  // Both Gram shapes: more centers than coordinates, and fewer.
  for (const auto& [K, F] : {std::pair{200, 10}, std::pair{20, 30}}) {
    const auto frames = lowRankTrajectories(K, F, s);
    EXPECT_NEAR(pcaCompactness(frames, 0), 100.0, 1e-3);
    EXPECT_NEAR(pcaCompactness(frames, 1), 100.0 * (4 + 1 + 0.25) / total, 1e-3) << K;
    EXPECT_NEAR(pcaCompactness(frames, 2), 100.0 * (1 + 0.25) / total, 1e-3) << K;
    EXPECT_NEAR(pcaCompactness(frames, 3), 100.0 * 0.25 / total, 1e-3) << K;
    EXPECT_NEAR(pcaCompactness(frames, 4), 0.0, 1e-3) << K;
    EXPECT_NEAR(pcaCompactness(frames, 100), 0.0, 1e-3) << K;
  }
}

TEST(GeometryTrajectoryMetrics, RigidMotionNeedsThreeComponents) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  Points base(300, 3);
  for (Eigen::Index i = 0; i < base.rows(); ++i)
    base.row(i) << u(rng), u(rng), u(rng);
  std::vector<Points> frames;
  for (int f = 0; f < 20; ++f) {
    const Eigen::Matrix3f R =
        Eigen::AngleAxisf(0.2f * f, Eigen::Vector3f(1, 2, 0.5f).normalized()).toRotationMatrix();
    Points p = (base * R.transpose()).rowwise() + Eigen::RowVector3f(0.1f * f, 0, -0.05f * f);
    frames.push_back(p);
  }
  EXPECT_LT(pcaCompactness(frames, 3), 1e-6);
  EXPECT_GT(pcaCompactness(frames, 2), 1.0);
  // Jitter is what the measure sees.
  std::normal_distribution<float> noise(0.f, 0.01f);
  for (Points& p : frames)
    for (Eigen::Index i = 0; i < p.size(); ++i)
      p.data()[i] += noise(rng);
  EXPECT_GT(pcaCompactness(frames, 3), 1e-3);
}

TEST(GeometryTrajectoryMetrics, NearestTrajectoryDistancesAgainstBruteForce) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  const int K = 60, F = 7;
  std::vector<Points> frames(F, Points(K, 3));
  for (Points& p : frames)
    for (Eigen::Index i = 0; i < p.size(); ++i)
      p.data()[i] = u(rng);
  const auto d = nearestTrajectoryDistances(frames);
  const auto partner = nearestTrajectories(frames);
  ASSERT_EQ(d.size(), static_cast<size_t>(K));
  for (int i = 0; i < K; ++i) {
    double best = 1e300;
    int bestJ = -1;
    for (int j = 0; j < K; ++j) {
      if (j == i) continue;
      double sum = 0;
      for (const Points& p : frames)
        sum += (p.row(i) - p.row(j)).cast<double>().squaredNorm();
      if (sum < best) best = sum, bestJ = j;
    }
    EXPECT_NEAR(d[i], std::sqrt(best / F), 1e-6) << i;  // the test subtracts in float
    EXPECT_EQ(partner[i], bestJ) << i;
  }
}

TEST(GeometryTrajectoryMetrics, IrregularityOfALatticeAndOfAClump) {
  // A 5 × 5 × 5 lattice of spacing 0.5 translating: every center is 0.5 from its nearest.
  std::vector<Points> frames;
  for (int f = 0; f < 4; ++f) {
    Points p(125, 3);
    for (int i = 0; i < 125; ++i)
      p.row(i) << 0.5f * (i % 5) + 0.1f * f, 0.5f * ((i / 5) % 5), 0.5f * (i / 25) - 0.2f * f;
    frames.push_back(p);
  }
  auto d = nearestTrajectoryDistances(frames);
  for (double v : d)
    EXPECT_NEAR(v, 0.5, 1e-6);
  EXPECT_NEAR(irregularity(d), 0.0, 1e-6);
  // Center 0 moved next to center 1, 0.1 away and out of the lattice (nobody else comes
  // nearer than 0.5 to it), in every frame: d_0 = d_1 = 0.1.
  for (Points& p : frames)
    p.row(0) = p.row(1) + Eigen::RowVector3f(0, -0.1f, 0);
  d = nearestTrajectoryDistances(frames);
  EXPECT_NEAR(d[0], 0.1, 1e-6);
  EXPECT_NEAR(d[1], 0.1, 1e-6);
  // The population std / mean of {0.1, 0.1, 0.5 × 123}, by hand.
  const double mean = (0.2 + 0.5 * 123) / 125;
  const double var = (2 * (0.1 - mean) * (0.1 - mean) + 123 * (0.5 - mean) * (0.5 - mean)) / 125;
  EXPECT_NEAR(irregularity(d), std::sqrt(var) / mean, 1e-6);
}

TEST(GeometryTrajectoryMetrics, FramesWithDifferentCountsAreAnError) {
  std::vector<Points> frames{Points(3, 3), Points(4, 3)};
  frames[0].setZero();
  frames[1].setZero();
  EXPECT_THROW(pcaCompactness(frames, 1), Error);
  EXPECT_THROW(nearestTrajectoryDistances(frames), Error);
}

}  // namespace
}  // namespace tvm
