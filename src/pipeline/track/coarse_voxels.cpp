#include "pipeline/track/coarse_voxels.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <array>
#include <cassert>
#include <numeric>

namespace tvm {
namespace {

struct Block {
  int64_t count = 0;
  std::array<int64_t, 3> sum{0, 0, 0};
};

// The axis along which the voxels are already in nondecreasing order (a grid's voxels are,
// along y), or -1.
int sortedAxis(const VoxelCoords& coords) {
  for (int axis : {1, 2, 0}) {
    bool sorted = true;
    for (Eigen::Index v = 1; v < coords.rows() && sorted; ++v)
      sorted = coords(v, axis) >= coords(v - 1, axis);
    if (sorted) return axis;
  }
  return -1;
}

}  // namespace

VoxelSet coarsenVoxels(const VoxelSet& fine, int factor) {
  assert(fine.weight.empty() && factor >= 1);
  if (factor == 1) return fine;
  const VoxelCoords& coords = fine.coords;
  const Eigen::Index n = coords.rows();
  // Voxels are gathered slab by slab (one block thick along `axis`) into a 2D array of the
  // slab's blocks; a counting sort by slab when no axis is in order already.
  int axis = sortedAxis(coords);
  const bool sorted = axis >= 0;
  if (!sorted) axis = 1;
  const int b = (axis + 1) % 3, c = (axis + 2) % 3;
  const Eigen::Vector3i blocks = (fine.spec.dims.array() + factor - 1) / factor;
  const int slabs = blocks[axis];
  std::vector<int64_t> start(static_cast<size_t>(slabs) + 1, 0);
  for (Eigen::Index v = 0; v < n; ++v)
    ++start[coords(v, axis) / factor + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<int64_t> order;
  if (!sorted) {
    order.resize(static_cast<size_t>(n));
    std::vector<int64_t> next(start.begin(), start.end() - 1);
    for (Eigen::Index v = 0; v < n; ++v)
      order[next[coords(v, axis) / factor]++] = v;
  }
  const size_t plane = static_cast<size_t>(blocks[b]) * blocks[c];
  tbb::enumerable_thread_specific<std::vector<Block>> scratch(
      [&] { return std::vector<Block>(plane); });
  std::vector<std::vector<Block>> perSlab(static_cast<size_t>(slabs));
  tbb::parallel_for(0, slabs, [&](int s) {
    std::vector<Block>& grid = scratch.local();
    for (int64_t at = start[s]; at < start[s + 1]; ++at) {
      const Eigen::Index v = sorted ? at : order[at];
      Block& block =
          grid[static_cast<size_t>(coords(v, c) / factor) * blocks[b] + coords(v, b) / factor];
      ++block.count;
      for (int d = 0; d < 3; ++d)
        block.sum[d] += coords(v, d);
    }
    for (Block& block : grid)
      if (block.count > 0) {
        perSlab[s].push_back(block);
        block = Block{};
      }
  });
  size_t total = 0;
  for (const auto& slab : perSlab)
    total += slab.size();
  VoxelSet coarse;
  coarse.spec = fine.spec;
  coarse.coords.resize(static_cast<Eigen::Index>(total), 3);
  coarse.centers.resize(static_cast<Eigen::Index>(total), 3);
  coarse.weight.resize(total);
  const double a = fine.spec.voxelSize;
  Eigen::Index row = 0;
  for (const auto& slab : perSlab)
    for (const Block& block : slab) {
      coarse.weight[row] = static_cast<int32_t>(block.count);
      for (int d = 0; d < 3; ++d) {
        coarse.coords(row, d) = static_cast<int32_t>(block.sum[d]);
        const double mean = static_cast<double>(block.sum[d]) / block.count;
        coarse.centers(row, d) = static_cast<float>(fine.spec.origin[d] + a * (mean + 0.5));
      }
      ++row;
    }
  return coarse;
}

}  // namespace tvm
