#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/formats/sequence_loader.h"
#include "pipeline/quality/tracking_quality.h"
#include "pipeline/track/parity_voxelizer.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

TEST(QualityTracking, DfuIsTheRelativeStandardDeviation) {
  EXPECT_DOUBLE_EQ(dfu({10, 10, 10}), 0.0);
  // mean 10, population std 5.
  EXPECT_DOUBLE_EQ(dfu({5, 15, 5, 15}), 0.5);
  EXPECT_DOUBLE_EQ(dfu({}), 0.0);
}

TEST(QualityTracking, CountsCellsAndCentersOutsideOnAKnownGrid) {
  GridSpec spec;
  spec.dims = {2, 1, 4};  // voxel size 1, origin 0
  // Column 0: k = 0, 1 inside; column 1: k = 0..3 inside.
  const VoxelGrid grid(spec, {{{0, 2}}, {{0, 4}}});
  Points centers(3, 3);
  centers << 0.5f, 0.5f, 0.5f,  // voxel (0,0,0): inside
      1.5f, 0.5f, 3.5f,         // voxel (1,0,3): inside
      0.5f, 0.5f, 3.5f;         // voxel (0,0,3): outside
  EXPECT_EQ(centersOutside(grid, centers), std::vector<int>{2});
  Points offGrid(1, 3);
  offGrid << -0.5f, 0.5f, 0.5f;
  EXPECT_EQ(centersOutside(grid, offGrid).size(), 1u);
  // Nearest-center cells of the 6 voxels, by hand: (0,0,0), (0,0,1), (1,0,0), (1,0,1) are
  // nearest center 0 or 2, ... counted directly.
  const auto counts = cellVoxelCounts(grid, centers);
  int64_t total = 0;
  for (int64_t n : counts)
    total += n;
  EXPECT_EQ(total, 6);
  EXPECT_EQ(counts[1], 2);  // (1,0,2) and (1,0,3)
}

TEST(QualityTracking, ShippedPentCentersAreMeasured) {
  TVM_REQUIRE_SHARED(folder, "pent");
  Sequence pent = loadSequence(folder);
  pent.frames.resize(3);
  VoxelizerOptions options;
  options.resolution = 48;
  const SequenceQuality q = measureQuality(pent, options);
  ASSERT_EQ(q.frames.size(), 3u);
  // Independent check of frame 0's DFU: brute-force nearest centers over the voxels.
  Mesh mesh{pent.frames[0].vertices, pent.frames[0].triangles};
  double maxSide = 0;
  for (const Frame& f : pent.frames)
    maxSide = std::max<double>(
        maxSide, (f.vertices.colwise().maxCoeff() - f.vertices.colwise().minCoeff()).maxCoeff());
  const VoxelGrid grid = voxelizeByParity(mesh, gridSpecForVoxelSize(mesh, maxSide / 48));
  const Points voxels = grid.occupiedCenters();
  const Points& centers = *pent.frames[0].centers;
  std::vector<int64_t> counts(static_cast<size_t>(centers.rows()), 0);
  for (Eigen::Index v = 0; v < voxels.rows(); ++v) {
    Eigen::Index best;
    (centers.rowwise() - voxels.row(v)).rowwise().squaredNorm().minCoeff(&best);
    ++counts[best];
  }
  EXPECT_NEAR(q.frames[0].dfu, dfu(counts), 1e-3);
  EXPECT_GT(q.frames[0].dfu, 0.0);
  EXPECT_LE(q.maxOutside, 50);  // the reference tracker keeps nearly all centers inside
}

TEST(QualityTracking, UntrackedSequenceIsAnError) {
  Sequence sequence;
  sequence.frames.resize(1);
  EXPECT_THROW(measureQuality(sequence, VoxelizerOptions{}), Error);
}

}  // namespace
}  // namespace tvm
