#include <gtest/gtest.h>

#include "pipeline/track/voxel_grid.h"

namespace tvm {
namespace {

TEST(TrackVoxelGrid, SpecFollowsTheLongestSide) {
  Mesh mesh;
  mesh.vertices.resize(2, 3);
  mesh.vertices << 1, 2, 3, 5, 3, 3.5f;  // extent 4 × 1 × 0.5
  const GridSpec spec = gridSpecForMesh(mesh, 10);
  EXPECT_EQ(spec.voxelSize, static_cast<double>(4.0f / 10));  // in float32, as the reference
  EXPECT_EQ(spec.dims, Eigen::Vector3i(10, 3, 2));            // ceil(1/0.4), ceil(0.5/0.4)
  EXPECT_EQ(spec.origin, Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(spec.voxelCenter(0, 0, 0).isApprox(Eigen::Vector3d(1.2, 2.2, 3.2), 1e-7));
}

TEST(TrackVoxelGrid, RunsMatchTheFlagsTheyCameFrom) {
  GridSpec spec;
  spec.dims = {2, 1, 7};
  const std::vector<uint8_t> a{0, 1, 1, 0, 1, 0, 1}, b{1, 1, 1, 1, 1, 1, 1};
  const VoxelGrid grid(spec, {runsFromFlags(a), runsFromFlags(b)});
  EXPECT_EQ(grid.occupiedCount(), 4 + 7);
  EXPECT_EQ(grid.runCount(), 3 + 1);
  for (int k = 0; k < 7; ++k) {
    EXPECT_EQ(grid.inside(0, 0, k), a[k] != 0) << k;
    EXPECT_EQ(grid.inside(1, 0, k), b[k] != 0) << k;
  }
  EXPECT_FALSE(grid.inside(0, 0, 7));
  EXPECT_FALSE(grid.inside(-1, 0, 1));
  const auto voxels = grid.occupiedVoxels();
  ASSERT_EQ(voxels.rows(), 11);
  EXPECT_EQ(voxels.row(0), Eigen::RowVector3i(0, 0, 1));
  EXPECT_EQ(voxels.row(4), Eigen::RowVector3i(1, 0, 0));
}

}  // namespace
}  // namespace tvm
