// Errors against a known motion: the closed form of the mean map error over a cell against
// the sum over its voxels, and the ground truth's local affine motion against mapPoint.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "pipeline/model/error.h"
#include "pipeline/quality/ground_truth_error.h"
#include "pipeline/synth/clips.h"
#include "pipeline/track/parity_voxelizer.h"
#include "pipeline/track/voxel_cells.h"
#include "track_test_helpers.h"

namespace tvm {
namespace {

TEST(QualityGroundTruth, MeanMapErrorClosedFormMatchesTheVoxelSum) {
  const Mesh torus = test::torusMesh(1.0, 0.4, 48, 24);
  const VoxelSet voxels = voxelSetOf(voxelizeByParity(torus, gridSpecForMesh(torus, 40)));
  ASSERT_GT(voxels.centers.rows(), 1000);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  Points centers(12, 3);
  for (Eigen::Index i = 0; i < centers.rows(); ++i)
    centers.row(i) = voxels.centers.row(static_cast<Eigen::Index>(rng() % voxels.centers.rows()));
  const auto cell = assignToNearest(voxels.centers, centers);
  const auto moments = cellMoments(voxels, cell, 12);
  // A general affine map against a rigid one.
  AffineMap a, b;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      a.linear(r, c) = (r == c ? 1.0 : 0.0) + 0.2 * u(rng);
  a.offset = Eigen::Vector3d(0.3, -0.1, 0.2);
  b.linear = Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  b.offset = Eigen::Vector3d(-0.2, 0.4, 0.0);
  std::vector<double> sum(12, 0.0);
  std::vector<int> count(12, 0);
  for (Eigen::Index v = 0; v < voxels.centers.rows(); ++v) {
    const Eigen::Vector3d x = voxels.centers.row(v).cast<double>().transpose();
    sum[cell[v]] += ((a.linear * x + a.offset) - (b.linear * x + b.offset)).squaredNorm();
    ++count[cell[v]];
  }
  for (int i = 0; i < 12; ++i) {
    ASSERT_GT(count[i], 0);
    const double brute = sum[i] / count[i];
    EXPECT_NEAR(meanMapErrorSquared(a, b, moments[i]), brute, 1e-6 * (1 + brute)) << i;
  }
  EXPECT_NEAR(meanMapErrorSquared(a, a, moments[0]), 0.0, 1e-9);
}

TEST(QualityGroundTruth, LocalMotionAgreesWithMapPoint) {
  auto body = std::make_shared<const synth::Humanoid>();
  const synth::GroundTruth truth(body, synth::clipPoses(*body, synth::Clip::Wave, 6));
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(-0.3f, 0.3f);
  for (int k = 0; k < 40; ++k) {
    const Eigen::Vector3f p(u(rng), 1.0f + 3.f * u(rng), u(rng));
    const AffineMap motion = groundTruthMotion(truth, 1, 4, p);
    const Eigen::Vector3d expected = synth::mapPoint(truth, 1, 4, p).cast<double>();
    EXPECT_LT((motion.linear * p.cast<double>() + motion.offset - expected).norm(), 1e-5) << k;
  }
  // On the forearm, far from joints, one bone moves its whole neighbourhood rigidly.
  const int fore = body->skeleton().require("forearm_r");
  const auto& bone = body->skeleton().bone(fore);
  const Eigen::Vector3f mid = synth::apply(truth.pose(1)[fore], 0.5f * (bone.joint + bone.tail));
  const AffineMap motion = groundTruthMotion(truth, 1, 4, mid);
  EXPECT_NEAR((motion.linear.transpose() * motion.linear - Eigen::Matrix3d::Identity()).norm(), 0,
              1e-5);
  const Eigen::Vector3f q = mid + Eigen::Vector3f(0.01f, 0.005f, -0.01f);
  EXPECT_LT((motion.linear * q.cast<double>() + motion.offset -
             synth::mapPoint(truth, 1, 4, q).cast<double>())
                .norm(),
            1e-5);
}

TEST(QualityGroundTruth, CentersCarriedByTheTruthHaveNoError) {
  auto body = std::make_shared<const synth::Humanoid>();
  const synth::GroundTruth truth(body, synth::clipPoses(*body, synth::Clip::Walk, 5));
  Points c0(3, 3);
  c0 << 0.0f, 1.0f, 0.0f, 0.1f, 1.3f, 0.0f, -0.1f, 0.6f, 0.02f;
  std::vector<Points> frames;
  for (int f = 0; f < 5; ++f)
    frames.push_back(synth::mapPoints(truth, 0, f, c0));
  frames[3](1, 0) += 0.25f;  // one center off by 0.25 in frame 3
  const auto e = groundTruthSquaredErrors(frames, truth);
  for (int f = 0; f < 5; ++f)
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(e[f][i], f == 3 && i == 1 ? 0.0625 : 0.0, 1e-6) << f << " " << i;
  frames.resize(6, frames[0]);
  EXPECT_THROW(groundTruthSquaredErrors(frames, truth), Error);
}

}  // namespace
}  // namespace tvm
