// Anderson acceleration against closed forms: on an affine contraction x ← A x + b the fixed
// point is the solution of (I − A) x = b (Eigen's LU), which plain iteration reaches slowly
// when A's spectral radius is near 1; the mixer must reach it in far fewer steps.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/QR>

#include "pipeline/track/anderson_mixer.h"

namespace tvm {
namespace {

struct AffineMap {
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
  Eigen::VectorXd operator()(const Eigen::VectorXd& x) const { return A * x + b; }
  Eigen::VectorXd fixedPoint() const {
    return (Eigen::MatrixXd::Identity(b.size(), b.size()) - A).lu().solve(b);
  }
};

// A symmetric map with eigenvalues spread over [0, 0.98]: plain iteration needs ~700 steps
// for a 1e-6 reduction.
AffineMap slowContraction(int n) {
  const Eigen::MatrixXd q =
      Eigen::HouseholderQR<Eigen::MatrixXd>(Eigen::MatrixXd::Random(n, n)).householderQ();
  const Eigen::VectorXd eigen = Eigen::VectorXd::LinSpaced(n, 0.0, 0.98);
  return {q * eigen.asDiagonal() * q.transpose(), Eigen::VectorXd::Random(n)};
}

int stepsToReach(const AffineMap& map, int depth, double tolerance, int cap) {
  AndersonMixer mixer(depth);
  const Eigen::VectorXd solution = map.fixedPoint();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(map.b.size());
  for (int step = 0; step < cap; ++step) {
    if ((x - solution).norm() < tolerance * solution.norm()) return step;
    x = mixer.mix(x, map(x));
  }
  return cap;
}

TEST(TrackAndersonMixer, ReachesTheFixedPointOfASlowContractionFarSooner) {
  const AffineMap map = slowContraction(12);
  const int plain = stepsToReach(map, 0, 1e-6, 5000);
  const int mixed = stepsToReach(map, 6, 1e-6, 5000);
  EXPECT_GT(plain, 400);
  EXPECT_LT(mixed, plain / 10) << "plain iteration took " << plain;
}

TEST(TrackAndersonMixer, DepthZeroIsThePlainIteration) {
  const AffineMap map = slowContraction(5);
  AndersonMixer mixer(0);
  Eigen::VectorXd x = Eigen::VectorXd::Ones(5);
  for (int step = 0; step < 10; ++step) {
    const Eigen::VectorXd g = map(x);
    const Eigen::VectorXd next = mixer.mix(x, g);
    ASSERT_EQ(next, g);
    x = next;
  }
}

TEST(TrackAndersonMixer, ResetForgetsTheHistory) {
  const AffineMap map = slowContraction(5);
  AndersonMixer mixer(4);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(5);
  for (int step = 0; step < 3; ++step)
    x = mixer.mix(x, map(x));
  EXPECT_EQ(mixer.history(), 2);
  mixer.reset();
  EXPECT_EQ(mixer.history(), 0);
  const Eigen::VectorXd g = map(x);
  EXPECT_EQ(mixer.mix(x, g), g);  // nothing to mix with yet
}

}  // namespace
}  // namespace tvm
