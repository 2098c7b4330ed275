// Kabsch against Eigen::umeyama (without scaling), the independent reference.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>
#include <vector>

#include "pipeline/geometry/kabsch.h"

namespace tvm {
namespace {

Points randomPoints(int n, std::mt19937& rng) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  Points p(n, 3);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 3; ++j)
      p(i, j) = u(rng);
  return p;
}

Eigen::Matrix4d umeyamaOf(const Points& from, const Points& to) {
  const Eigen::Matrix3Xd a = from.cast<double>().transpose();
  const Eigen::Matrix3Xd b = to.cast<double>().transpose();
  return Eigen::umeyama(a, b, false);
}

void expectSame(const RigidTransform& t, const Eigen::Matrix4d& reference, double tolerance) {
  EXPECT_LT((t.rotation.cast<double>() - reference.topLeftCorner<3, 3>()).norm(), tolerance);
  EXPECT_LT((t.translation.cast<double>() - reference.topRightCorner<3, 1>()).norm(), tolerance);
  EXPECT_NEAR(t.rotation.cast<double>().determinant(), 1.0, 1e-5);
}

TEST(Kabsch, MatchesUmeyamaOnNoisyRigidMotions) {
  std::mt19937 rng(7);
  std::normal_distribution<float> noise(0.0f, 0.02f);
  for (int trial = 0; trial < 20; ++trial) {
    const Points from = randomPoints(30, rng);
    const Eigen::Matrix3f r = Eigen::Quaternionf::UnitRandom().toRotationMatrix();
    const Eigen::Vector3f t = Eigen::Vector3f::Random();
    Points to(from.rows(), 3);
    for (int i = 0; i < from.rows(); ++i)
      to.row(i) = (r * from.row(i).transpose() + t).transpose() +
                  Eigen::RowVector3f(noise(rng), noise(rng), noise(rng));
    expectSame(kabsch(from, to), umeyamaOf(from, to), 1e-5);
  }
}

TEST(Kabsch, ReflectedTargetGivesTheUmeyamaRotationNotAReflection) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 10; ++trial) {
    const Points from = randomPoints(12, rng);
    Points to = from;
    to.col(0) *= -1.0f;  // a mirror image: the best orthogonal map has det −1
    to += Points::Constant(to.rows(), 3, 0.3f);
    const RigidTransform t = kabsch(from, to);
    expectSame(t, umeyamaOf(from, to), 1e-5);
  }
}

TEST(Kabsch, PlanarAndDegenerateSetsStayRotations) {
  // Coplanar points: H has a zero singular value, det(V Uᵀ) may be either sign.
  Points from(4, 3), to(4, 3);
  from << 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0;
  const Eigen::Matrix3f r = Eigen::AngleAxisf(0.7f, Eigen::Vector3f::UnitZ()).toRotationMatrix();
  for (int i = 0; i < 4; ++i)
    to.row(i) = (r * from.row(i).transpose()).transpose();
  const RigidTransform t = kabsch(from, to);
  expectSame(t, umeyamaOf(from, to), 1e-5);
  EXPECT_LT((t.rotation - r).norm(), 1e-5);
}

TEST(Kabsch, WeightsActLikeRepeatedPoints) {
  // Integer weights are the same as listing a point that many times: an independent check
  // of the weighted centroids and covariance through umeyama on the repeated set.
  std::mt19937 rng(3);
  const Points from = randomPoints(40, rng);
  const Points to = randomPoints(40, rng);  // no rigid relation: the weights matter
  std::vector<int> rows;
  std::vector<float> weights;
  std::vector<int> repeated;
  for (int i = 0; i < 40; i += 2) {
    rows.push_back(i);
    const int w = 1 + (i % 3);
    weights.push_back(static_cast<float>(w));
    for (int k = 0; k < w; ++k)
      repeated.push_back(i);
  }
  Points a(repeated.size(), 3), b(repeated.size(), 3);
  for (size_t k = 0; k < repeated.size(); ++k) {
    a.row(k) = from.row(repeated[k]);
    b.row(k) = to.row(repeated[k]);
  }
  expectSame(kabsch(from, to, rows, weights), umeyamaOf(a, b), 1e-5);
  // Scaling all weights changes nothing (the centroids are normalised once, correctly).
  for (float& w : weights)
    w *= 0.01f;
  expectSame(kabsch(from, to, rows, weights), umeyamaOf(a, b), 1e-5);
}

}  // namespace
}  // namespace tvm
