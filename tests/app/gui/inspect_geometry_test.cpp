// The Inspect mode's two pieces of geometry against brute force: a center's voxel cell (the
// inside voxels nearer to it than to any other center) and each vertex's distance to the
// nearest center.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <tuple>

#include "app/gui/inspect/inspect_scene.h"
#include "widgets/cell_voxels_presenter.h"

namespace tvm {
namespace {

Points randomPoints(int n, float extent, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> u(0.0f, extent);
  Points p(n, 3);
  for (int i = 0; i < n; ++i)
    p.row(i) << u(random), u(random), u(random);
  return p;
}

// A solid ball of radius 7 voxels in a 20³ grid.
VoxelGrid ballGrid() {
  GridSpec spec;
  spec.voxelSize = 0.5;
  spec.dims = Eigen::Vector3i(20, 20, 20);
  std::vector<std::vector<ZRun>> columns(400);
  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 20; ++i) {
      int begin = -1, end = -1;
      for (int k = 0; k < 20; ++k) {
        const double d = std::hypot(i - 9.5, j - 9.5, k - 9.5);
        if (d <= 7.0) {
          if (begin < 0) begin = k;
          end = k + 1;
        }
      }
      if (begin >= 0) columns[i + 20 * j].push_back({begin, end});
    }
  return VoxelGrid(spec, columns);
}

TEST(InspectGeometry, ACellIsTheInsideVoxelsNearestToItsCenter) {
  const VoxelGrid grid = ballGrid();
  const Points centers = randomPoints(12, 10.0f, 7);
  for (int center : {0, 5, 11}) {
    // Brute force over every voxel of the grid and every center.
    std::set<std::tuple<int, int, int>> expected;
    for (int i = 0; i < 20; ++i)
      for (int j = 0; j < 20; ++j)
        for (int k = 0; k < 20; ++k) {
          if (!grid.inside(i, j, k)) continue;
          const Eigen::Vector3d p = grid.spec().voxelCenter(i, j, k);
          int nearest = -1;
          double best = std::numeric_limits<double>::max();
          for (int c = 0; c < centers.rows(); ++c) {
            const double d = (p - centers.row(c).transpose().cast<double>()).squaredNorm();
            if (d < best) best = d, nearest = c;
          }
          if (nearest == center) expected.insert({i, j, k});
        }
    const Points cell = cellVoxelCenters(grid, centers, center, 20.0);  // reach: the grid
    std::set<std::tuple<int, int, int>> found;
    for (Eigen::Index r = 0; r < cell.rows(); ++r) {
      const Eigen::Vector3f v = (cell.row(r).transpose() / 0.5f).array() - 0.5f;
      found.insert({static_cast<int>(std::lround(v.x())), static_cast<int>(std::lround(v.y())),
                    static_cast<int>(std::lround(v.z()))});
    }
    EXPECT_EQ(found, expected) << "center " << center;
  }
  EXPECT_EQ(cellVoxelCenters(grid, centers, 12, 20.0).rows(), 0);  // no such center
}

TEST(InspectGeometry, EachVertexGetsItsDistanceToTheNearestCenter) {
  const Points vertices = randomPoints(300, 5.0f, 3);
  const Points centers = randomPoints(40, 5.0f, 4);
  const std::vector<float> distances = nearestCenterDistances(vertices, centers);
  ASSERT_EQ(distances.size(), 300u);
  for (int v = 0; v < vertices.rows(); ++v) {
    float best = std::numeric_limits<float>::max();
    for (int c = 0; c < centers.rows(); ++c)
      best = std::min(best, (vertices.row(v) - centers.row(c)).norm());
    EXPECT_NEAR(distances[v], best, 1e-5f) << "vertex " << v;
  }
}

}  // namespace
}  // namespace tvm
