#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "pipeline/track/lloyd_sampling.h"
#include "pipeline/track/parity_voxelizer.h"
#include "track_test_helpers.h"

namespace tvm {
namespace {

VoxelSet torusVoxels() {
  const Mesh torus = test::torusMesh(1.0, 0.4, 40, 20);
  return voxelSetOf(voxelizeByParity(torus, gridSpecForMesh(torus, 48)));
}

TEST(TrackLloyd, SameSeedSameCentersOtherSeedOtherCenters) {
  const VoxelSet voxels = torusVoxels();
  LloydOptions options;
  options.centers = 60;
  options.iterations = 20;
  const LloydResult a = lloydSample(voxels, options), b = lloydSample(voxels, options);
  EXPECT_EQ(a.centers, b.centers);
  options.seed = 2;
  EXPECT_NE(lloydSample(voxels, options).centers, a.centers);
}

TEST(TrackLloyd, CentersAreInsideAndCellsBalanced) {
  const Mesh torus = test::torusMesh(1.0, 0.4, 40, 20);
  const VoxelGrid grid = voxelizeByParity(torus, gridSpecForMesh(torus, 48));
  const VoxelSet voxels = voxelSetOf(grid);
  LloydOptions options;
  options.centers = 60;
  options.iterations = 40;
  const LloydResult result = lloydSample(voxels, options);
  ASSERT_EQ(result.centers.rows(), 60);
  const GridSpec& s = grid.spec();
  for (Eigen::Index c = 0; c < result.centers.rows(); ++c) {
    const Eigen::Vector3d g =
        (result.centers.row(c).cast<double>().transpose() - s.origin) / s.voxelSize;
    EXPECT_TRUE(grid.inside(static_cast<int>(std::floor(g.x())),
                            static_cast<int>(std::floor(g.y())),
                            static_cast<int>(std::floor(g.z()))))
        << "center " << c;
  }
  // Cells by brute-force nearest center; a Lloyd-relaxed sampling has similar cell sizes,
  // random seeds alone do not.
  const auto dfu = [&](const Points& centers) {
    std::vector<double> count(static_cast<size_t>(centers.rows()), 0);
    for (Eigen::Index v = 0; v < voxels.centers.rows(); ++v) {
      Eigen::Index best;
      (centers.rowwise() - voxels.centers.row(v)).rowwise().squaredNorm().minCoeff(&best);
      count[best] += 1;
    }
    double mean = 0, var = 0;
    for (double n : count)
      mean += n / count.size();
    for (double n : count)
      var += (n - mean) * (n - mean) / count.size();
    return std::sqrt(var) / mean;
  };
  options.iterations = 0;
  const double seeded = dfu(lloydSample(voxels, options).centers);
  const double relaxed = dfu(result.centers);
  EXPECT_LT(relaxed, 0.15);
  EXPECT_LT(relaxed, 0.5 * seeded);
}

// Every voxel of a w × h × d box (unit voxels, origin 0): a convex volume, so every cell
// centroid is inside and a converged sampling has every center on its centroid.
VoxelSet boxVoxels(int w, int h, int d) {
  VoxelSet set;
  set.spec.origin = Eigen::Vector3d::Zero();
  set.spec.voxelSize = 1.0;
  set.spec.dims = Eigen::Vector3i(w, h, d);
  set.coords.resize(static_cast<Eigen::Index>(w) * h * d, 3);
  set.centers.resize(set.coords.rows(), 3);
  Eigen::Index v = 0;
  for (int k = 0; k < d; ++k)
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i, ++v) {
        set.coords.row(v) << i, j, k;
        set.centers.row(v) << i + 0.5f, j + 0.5f, k + 0.5f;
      }
  return set;
}

// Largest distance from a center to the centroid of its cell, cells by brute force.
double largestCentroidOffset(const VoxelSet& voxels, const Points& centers) {
  std::vector<Eigen::Vector3d> sum(static_cast<size_t>(centers.rows()), Eigen::Vector3d::Zero());
  std::vector<int> count(static_cast<size_t>(centers.rows()), 0);
  for (Eigen::Index v = 0; v < voxels.centers.rows(); ++v) {
    Eigen::Index best;
    (centers.rowwise() - voxels.centers.row(v)).rowwise().squaredNorm().minCoeff(&best);
    sum[best] += voxels.centers.row(v).cast<double>().transpose();
    count[best] += 1;
  }
  double worst = 0;
  for (Eigen::Index c = 0; c < centers.rows(); ++c)
    if (count[c] > 0)
      worst =
          std::max(worst, (centers.row(c).cast<double>().transpose() - sum[c] / count[c]).norm());
  return worst;
}

TEST(TrackLloyd, DefaultsConvergeToACentroidalTessellation) {
  // Tracking finishes whatever relaxation the sampling leaves undone, as drift (on pent the
  // reference's 100 steps leave 1.5 voxels RMS of it): the defaults run until centers settle
  // on their cells' centroids.
  const VoxelSet voxels = boxVoxels(30, 24, 18);
  LloydOptions options;
  options.centers = 80;
  const LloydResult result = lloydSample(voxels, options);
  EXPECT_LT(result.iterations, options.iterations);                // stopped by the tolerance
  EXPECT_LT(largestCentroidOffset(voxels, result.centers), 0.01);  // voxels
}

TEST(TrackLloyd, TooFewVoxelsIsAnError) {
  const VoxelSet voxels = torusVoxels();
  LloydOptions options;
  options.centers = static_cast<int>(voxels.centers.rows()) + 1;
  EXPECT_THROW(lloydSample(voxels, options), Error);
}

}  // namespace
}  // namespace tvm
