// Components of inside voxels against a brute-force flood fill over a dense grid: random
// blobs (touching, nested in columns, diagonal neighbours that are not 6-connected), and the
// filter keeps exactly the voxels of large enough components, in order.
#include <gtest/gtest.h>

#include <queue>
#include <random>

#include "pipeline/track/voxel_components.h"

namespace tvm {
namespace {

constexpr int kN = 24;

VoxelSet setOf(const std::vector<uint8_t>& dense) {
  VoxelSet set;
  set.spec.dims = Eigen::Vector3i(kN, kN, kN);
  std::vector<Eigen::Vector3i> cells;
  for (int j = 0; j < kN; ++j)  // the grid's order: columns x fastest, then z
    for (int i = 0; i < kN; ++i)
      for (int k = 0; k < kN; ++k)
        if (dense[(k * kN + j) * kN + i]) cells.emplace_back(i, j, k);
  set.coords.resize(static_cast<Eigen::Index>(cells.size()), 3);
  set.centers.resize(static_cast<Eigen::Index>(cells.size()), 3);
  for (size_t v = 0; v < cells.size(); ++v) {
    set.coords.row(static_cast<Eigen::Index>(v)) = cells[v].transpose();
    set.centers.row(static_cast<Eigen::Index>(v)) =
        (cells[v].cast<float>().array() + 0.5f).matrix().transpose();
  }
  return set;
}

// Flood fill over the dense grid: the size of each voxel's component.
std::vector<int64_t> floodSizes(const std::vector<uint8_t>& dense, const VoxelSet& set) {
  std::vector<int> label(dense.size(), -1);
  std::vector<int64_t> size;
  const auto at = [](int i, int j, int k) { return (k * kN + j) * kN + i; };
  for (int k = 0; k < kN; ++k)
    for (int j = 0; j < kN; ++j)
      for (int i = 0; i < kN; ++i) {
        if (!dense[at(i, j, k)] || label[at(i, j, k)] >= 0) continue;
        const int id = static_cast<int>(size.size());
        size.push_back(0);
        std::queue<Eigen::Vector3i> open;
        open.emplace(i, j, k);
        label[at(i, j, k)] = id;
        while (!open.empty()) {
          const Eigen::Vector3i p = open.front();
          open.pop();
          ++size[id];
          for (int d = 0; d < 6; ++d) {
            Eigen::Vector3i q = p;
            q[d / 2] += d % 2 ? 1 : -1;
            if ((q.array() < 0).any() || (q.array() >= kN).any()) continue;
            const int n = at(q.x(), q.y(), q.z());
            if (dense[n] && label[n] < 0) label[n] = id, open.push(q);
          }
        }
      }
  std::vector<int64_t> out;
  for (Eigen::Index v = 0; v < set.coords.rows(); ++v)
    out.push_back(size[label[at(set.coords(v, 0), set.coords(v, 1), set.coords(v, 2))]]);
  return out;
}

TEST(TrackVoxelComponents, SizesMatchAFloodFillAndTheFilterKeepsLargeComponents) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<uint8_t> dense(kN * kN * kN, 0);
    std::uniform_int_distribution<int> pos(0, kN - 1), len(1, 6);
    for (int blob = 0; blob < 30; ++blob) {  // boxes of random size: some touch, some not
      const int i = pos(rng), j = pos(rng), k = pos(rng), a = len(rng), b = len(rng), c = len(rng);
      for (int z = k; z < std::min(kN, k + c); ++z)
        for (int y = j; y < std::min(kN, j + b); ++y)
          for (int x = i; x < std::min(kN, i + a); ++x)
            dense[(z * kN + y) * kN + x] = 1;
    }
    dense[0] = 1, dense[(1 * kN + 1) * kN + 1] = 1;  // diagonal only: two components
    const VoxelSet set = setOf(dense);
    const std::vector<int64_t> expected = floodSizes(dense, set);
    ASSERT_EQ(componentSizes(set), expected) << "trial " << trial;
    const int64_t minVoxels = 20;
    const VoxelSet kept = withoutSmallComponents(set, minVoxels);
    Eigen::Index row = 0;
    for (Eigen::Index v = 0; v < set.coords.rows(); ++v)
      if (expected[static_cast<size_t>(v)] >= minVoxels) {
        ASSERT_LT(row, kept.coords.rows());
        EXPECT_EQ(kept.coords.row(row), set.coords.row(v));
        EXPECT_EQ(kept.centers.row(row++), set.centers.row(v));
      }
    EXPECT_EQ(row, kept.coords.rows());
  }
}

}  // namespace
}  // namespace tvm
