// The voxelizers against the exact winding number (an independent inside test) on closed
// meshes, and the fast winding number against the exact sum.
#include <gtest/gtest.h>

#include <random>

#include "enum_names_checks.h"
#include "pipeline/track/fast_winding_number.h"
#include "pipeline/track/parity_voxelizer.h"
#include "pipeline/track/voxelizer.h"
#include "pipeline/track/winding_number.h"
#include "track_test_helpers.h"

namespace tvm {
namespace {

// Fraction of voxels where `grid` disagrees with the exact winding number.
double mismatchWithExact(const Mesh& mesh, const VoxelGrid& grid) {
  const GridSpec& s = grid.spec();
  int64_t bad = 0;
  for (int k = 0; k < s.dims.z(); ++k)
    for (int j = 0; j < s.dims.y(); ++j)
      for (int i = 0; i < s.dims.x(); ++i)
        bad += grid.inside(i, j, k) != (windingNumber(mesh, s.voxelCenter(i, j, k)) > 0.5);
  return static_cast<double>(bad) / s.dims.prod();
}

TEST(TrackWindingNumber, ExactIsOneInsideAndZeroOutsideAClosedTorus) {
  const Mesh torus = test::torusMesh(1.0, 0.4, 24, 12, false);
  EXPECT_NEAR(windingNumber(torus, {1.0, 0.0, 0.0}), 1.0, 1e-9);
  EXPECT_NEAR(windingNumber(torus, {0.0, 0.0, 0.0}), 0.0, 1e-9);  // the hole
  EXPECT_NEAR(windingNumber(torus, {3.0, 1.0, 2.0}), 0.0, 1e-9);
}

TEST(TrackWindingNumber, FastMatchesTheExactSumOnRandomPoints) {
  const Mesh torus = test::torusMesh(1.0, 0.4, 64, 32);
  const auto errors = [&](double beta) {
    const FastWindingNumber fast(torus, beta);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.8, 1.8);
    double worst = 0, mean = 0;
    for (int n = 0; n < 300; ++n) {
      const Eigen::Vector3d q(u(rng), u(rng), u(rng));
      const double e = std::abs(fast(q) - windingNumber(torus, q));
      worst = std::max(worst, e);
      mean += e / 300;
    }
    return std::pair(worst, mean);
  };
  // Second-order far field: the error falls like (r/d)³, ~8× per doubling of β.
  const auto [worst2, mean2] = errors(2.0);
  const auto [worst4, mean4] = errors(4.0);
  EXPECT_LT(worst2, 0.03);
  EXPECT_LT(mean2, 0.006);
  EXPECT_LT(worst4, 0.004);
  EXPECT_LT(mean4, mean2 / 4);
}

TEST(TrackWindingNumber, FastIsExactWhenEveryClusterIsOpened) {
  const Mesh torus = test::torusMesh(1.0, 0.4, 16, 8);
  const FastWindingNumber fast(torus, 1e9);
  for (const Eigen::Vector3d& q : {Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector3d(1, 0, 0.1)})
    EXPECT_NEAR(fast(q), windingNumber(torus, q), 1e-12);
}

TEST(TrackParityVoxelizer, AgreesWithTheExactWindingNumberOnAClosedTorus) {
  const Mesh torus = test::torusMesh(1.0, 0.4, 32, 16);
  const VoxelGrid grid = voxelizeByParity(torus, gridSpecForMesh(torus, 30));
  EXPECT_GT(grid.occupiedCount(), 1000);
  EXPECT_EQ(mismatchWithExact(torus, grid), 0.0);
}

TEST(TrackVoxelizer, WindingNumberAgreesWithParityOnAClosedTorus) {
  const Mesh torus = test::torusMesh(1.0, 0.4, 40, 20);
  const GridSpec spec = gridSpecForMesh(torus, 48);
  const VoxelGrid parity = voxelizeByParity(torus, spec);
  const VoxelGrid winding = voxelizeByWindingNumber(torus, spec);
  int64_t bad = 0;
  for (int k = 0; k < spec.dims.z(); ++k)
    for (int j = 0; j < spec.dims.y(); ++j)
      for (int i = 0; i < spec.dims.x(); ++i)
        bad += parity.inside(i, j, k) != winding.inside(i, j, k);
  EXPECT_LE(bad, spec.dims.prod() / 10000);  // only voxels whose centre grazes the surface
  EXPECT_NEAR(static_cast<double>(winding.occupiedCount()), parity.occupiedCount(),
              0.001 * parity.occupiedCount());
}

TEST(TrackVoxelizer, AutomaticChoiceUsesTheWindingNumberForMeshesWithHoles) {
  const Mesh open = test::withHoles(test::torusMesh(1.0, 0.4, 40, 20), 37);
  Sequence sequence;
  sequence.frames.resize(2);
  for (Frame& f : sequence.frames) {
    f.vertices = open.vertices;
    f.triangles = open.triangles;
  }
  sequence.frames[1].vertices.col(0).array() += 0.5f;
  VoxelizerOptions options;
  options.resolution = 32;
  const SequenceVoxels voxels = voxelizeSequence(sequence, options);
  ASSERT_EQ(voxels.grids.size(), 2u);
  EXPECT_EQ(voxels.testUsed[0], InsideTest::WindingNumber);
  // A few missing triangles barely change the winding-number volume, and the mesh is
  // translated rigidly in frame 1, so both frames hold the same number of voxels up to
  // resampling.
  const Mesh closed = test::torusMesh(1.0, 0.4, 40, 20);
  const VoxelGrid reference = voxelizeByParity(closed, voxels.grids[0].spec());
  EXPECT_NEAR(static_cast<double>(voxels.grids[0].occupiedCount()), reference.occupiedCount(),
              0.03 * reference.occupiedCount());
  EXPECT_DOUBLE_EQ(voxels.grids[1].spec().voxelSize, voxels.grids[0].spec().voxelSize);
}

TEST(TrackVoxelizer, OneNamePerInsideTest) {
  test::expectEnumNames(insideTestNames(), "inside test",
                        {{InsideTest::Automatic, "auto"},
                         {InsideTest::Parity, "parity"},
                         {InsideTest::WindingNumber, "winding"}});
}
}  // namespace
}  // namespace tvm
