#include <gtest/gtest.h>

#include <cmath>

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

TEST(TrackLloyd, TooFewVoxelsIsAnError) {
  const VoxelSet voxels = torusVoxels();
  LloydOptions options;
  options.centers = static_cast<int>(voxels.centers.rows()) + 1;
  EXPECT_THROW(lloydSample(voxels, options), Error);
}

}  // namespace
}  // namespace tvm
