#include <gtest/gtest.h>

#include <random>

#include "pipeline/track/parity_voxelizer.h"
#include "pipeline/track/voxel_cells.h"
#include "track_test_helpers.h"

namespace tvm {
namespace {

std::vector<int32_t> bruteForceCells(const Points& voxels, const Points& centers) {
  std::vector<int32_t> cell(static_cast<size_t>(voxels.rows()));
  for (Eigen::Index v = 0; v < voxels.rows(); ++v) {
    Eigen::Index best;
    (centers.rowwise() - voxels.row(v)).rowwise().squaredNorm().minCoeff(&best);
    cell[v] = static_cast<int32_t>(best);
  }
  return cell;
}

// The incremental cells against brute force while jittered centers move, for a few centers
// (cells wider than the neighbour lists reach: the full search) and for many.
void checkIncrementalAgainstBruteForce(int centerCount, int grid, float jitterVoxels) {
  const Mesh torus = test::torusMesh(1.0, 0.4, 40, 20);
  const VoxelSet voxels = voxelSetOf(voxelizeByParity(torus, gridSpecForMesh(torus, grid)));
  std::mt19937 rng(3);
  Points centers(centerCount, 3);
  std::uniform_int_distribution<Eigen::Index> pick(0, voxels.centers.rows() - 1);
  for (Eigen::Index c = 0; c < centers.rows(); ++c)
    centers.row(c) = voxels.centers.row(pick(rng));
  IncrementalAssignment assignment(voxels);
  std::normal_distribution<float> jitter(0.0f,
                                         jitterVoxels * static_cast<float>(voxels.spec.voxelSize));
  int64_t skipped = 0;
  for (int step = 0; step < 6; ++step) {
    const auto& cells = assignment.update(centers);
    int64_t differ = 0;
    const auto reference = bruteForceCells(voxels.centers, centers);
    // Voxels on a lattice are often equidistant from two centers: either is right then.
    for (size_t v = 0; v < cells.size(); ++v) {
      const auto p = voxels.centers.row(static_cast<Eigen::Index>(v));
      const float mine = (centers.row(cells[v]) - p).squaredNorm();
      const float best = (centers.row(reference[v]) - p).squaredNorm();
      differ += mine > best * (1 + 1e-5f) + 1e-12f;
    }
    EXPECT_EQ(differ, 0) << "step " << step;
    // The kept cell sums are those of the cells.
    const auto kept = assignment.cellMeans();
    const auto direct = cellMoments(voxels, cells, centerCount, false);
    for (int c = 0; c < centerCount; ++c) {
      ASSERT_EQ(kept[c].count, direct[c].count) << "step " << step << " cell " << c;
      EXPECT_EQ(kept[c].mean, direct[c].mean);
    }
    if (step > 0) skipped += voxels.centers.rows() - assignment.lastQueried();
    for (Eigen::Index c = 0; c < centers.rows(); ++c)
      centers.row(c) += Eigen::RowVector3f(jitter(rng), jitter(rng), jitter(rng));
  }
  EXPECT_GT(skipped, 0);  // small moves leave most voxels alone
}

TEST(TrackVoxelCells, IncrementalAssignmentMatchesBruteForceAsCentersMove) {
  checkIncrementalAgainstBruteForce(40, 40, 0.3f);
  checkIncrementalAgainstBruteForce(400, 64, 0.2f);
  checkIncrementalAgainstBruteForce(400, 64, 0.03f);  // tracking-sized moves
}

TEST(TrackVoxelCells, IncrementalAssignmentDoesNotDependOnThreadScheduling) {
  const Mesh torus = test::torusMesh(1.0, 0.4, 40, 20);
  const VoxelSet voxels = voxelSetOf(voxelizeByParity(torus, gridSpecForMesh(torus, 48)));
  // Centers on voxel centres: many voxels are equidistant from two of them.
  Points centers(100, 3);
  for (int c = 0; c < 100; ++c)
    centers.row(c) = voxels.centers.row(c * (voxels.centers.rows() / 100));
  std::vector<int32_t> first;
  for (int run = 0; run < 3; ++run) {
    IncrementalAssignment assignment(voxels);
    const auto cells = assignment.update(centers);
    if (run == 0) first = cells;
    EXPECT_EQ(cells, first);
  }
  // Ties go to the lower index: the same as a brute force with that rule.
  std::vector<int32_t> expected(first.size());
  for (Eigen::Index v = 0; v < voxels.centers.rows(); ++v) {
    float best = INFINITY;
    for (int c = 0; c < 100; ++c) {
      const Eigen::RowVector3f d = voxels.centers.row(v) - centers.row(c);
      const float d2 = d.x() * d.x() + d.y() * d.y() + d.z() * d.z();
      if (d2 < best) best = d2, expected[v] = c;
    }
  }
  EXPECT_EQ(first, expected);
}

TEST(TrackVoxelCells, MomentsMatchDirectSums) {
  const Mesh torus = test::torusMesh(1.0, 0.4, 24, 12);
  const VoxelSet voxels = voxelSetOf(voxelizeByParity(torus, gridSpecForMesh(torus, 24)));
  Points centers(5, 3);
  for (int c = 0; c < 5; ++c)
    centers.row(c) = voxels.centers.row(c * 97);
  const auto cell = bruteForceCells(voxels.centers, centers);
  const auto moments = cellMoments(voxels, cell, 5);
  for (int c = 0; c < 5; ++c) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
    int64_t n = 0;
    for (Eigen::Index v = 0; v < voxels.centers.rows(); ++v) {
      if (cell[v] != c) continue;
      const Eigen::Vector3d p =
          voxels.spec.voxelCenter(voxels.coords(v, 0), voxels.coords(v, 1), voxels.coords(v, 2));
      mean += p;
      second += p * p.transpose();
      ++n;
    }
    ASSERT_EQ(moments[c].count, n);
    EXPECT_TRUE(moments[c].mean.isApprox(mean / n, 1e-12));
    EXPECT_TRUE(moments[c].second.isApprox(second / n, 1e-12));
  }
}

}  // namespace
}  // namespace tvm
