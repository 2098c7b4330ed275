#include "pipeline/track/lloyd_sampling.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <unordered_set>

#include "pipeline/model/error.h"

namespace tvm {
namespace {

// The voxel of `p` is inside when one of the set's voxels has its integer coordinates; a
// sorted key list answers that without the grid.
int64_t key(int64_t i, int64_t j, int64_t k) {
  return (k * (1 << 21) + j) * (1 << 21) + i;
}

}  // namespace

LloydResult lloydSample(const VoxelSet& voxels, const LloydOptions& options,
                        const Progress& progress) {
  const Eigen::Index n = voxels.centers.rows();
  const int K = options.centers;
  if (K <= 0) throw Error("sampling: the center count must be positive");
  if (n < K)
    throw Error("sampling: " + std::to_string(K) +
                " centers need at least as many inside voxels, " + "the first frame has " +
                std::to_string(n) + " (use a finer grid)");
  std::mt19937_64 rng(options.seed);
  // K distinct random voxels (partial Fisher–Yates over the indices).
  std::vector<int64_t> order(static_cast<size_t>(n));
  for (Eigen::Index v = 0; v < n; ++v)
    order[v] = v;
  LloydResult result;
  result.centers.resize(K, 3);
  for (int c = 0; c < K; ++c) {
    std::uniform_int_distribution<int64_t> pick(c, n - 1);
    std::swap(order[c], order[pick(rng)]);
    result.centers.row(c) = voxels.centers.row(order[c]);
  }

  const double a = voxels.spec.voxelSize;
  IncrementalAssignment assignment(voxels);
  for (int step = 0; step < options.iterations; ++step) {
    report(progress, static_cast<double>(step) / options.iterations, "sampling");
    assignment.update(result.centers);
    const auto moments = assignment.cellMeans();
    const bool last = step + 1 == options.iterations;
    const double omega = last ? 1.0 : options.overRelaxation;
    double moved = 0;
    for (int c = 0; c < K; ++c) {
      if (moments[c].count == 0) {
        // A center that lost every voxel (over-relaxation can throw one out): restart it at
        // a random voxel, drawn from the same seeded stream.
        std::uniform_int_distribution<Eigen::Index> pick(0, n - 1);
        result.centers.row(c) = voxels.centers.row(pick(rng));
        moved = INFINITY;
        continue;
      }
      const Eigen::Vector3d c0 = result.centers.row(c).cast<double>().transpose();
      const Eigen::Vector3d c1 = c0 + omega * (moments[c].mean - c0);
      moved = std::max(moved, (c1 - c0).norm());
      result.centers.row(c) = c1.cast<float>().transpose();
    }
    result.iterations = step + 1;
    if (options.tolerance > 0 && moved < options.tolerance * a) break;
  }

  // Final cells and energy; a centroid can fall outside a non-convex volume, so such a center
  // is moved to the voxel of its own cell nearest to it.
  result.cell = assignToNearest(voxels.centers, result.centers);
  const auto moments = cellMoments(voxels, result.cell, K, false);
  std::unordered_set<int64_t> inside;
  inside.reserve(static_cast<size_t>(n));
  for (Eigen::Index v = 0; v < n; ++v)
    inside.insert(key(voxels.coords(v, 0), voxels.coords(v, 1), voxels.coords(v, 2)));
  std::vector<int> outside;
  for (int c = 0; c < K; ++c) {
    const Eigen::Vector3d g =
        ((result.centers.row(c).cast<double>().transpose() - voxels.spec.origin) / a);
    const int64_t i = static_cast<int64_t>(std::floor(g.x())),
                  j = static_cast<int64_t>(std::floor(g.y())),
                  k = static_cast<int64_t>(std::floor(g.z()));
    if (i < 0 || j < 0 || k < 0 || !inside.count(key(i, j, k))) outside.push_back(c);
  }
  if (!outside.empty()) {
    std::vector<float> best(static_cast<size_t>(K), INFINITY);
    std::vector<Eigen::Index> bestVoxel(static_cast<size_t>(K), -1);
    for (Eigen::Index v = 0; v < n; ++v) {
      const int c = result.cell[v];
      const float d = (voxels.centers.row(v) - result.centers.row(c)).squaredNorm();
      if (d < best[c]) best[c] = d, bestVoxel[c] = v;
    }
    for (int c : outside)
      if (bestVoxel[c] >= 0) result.centers.row(c) = voxels.centers.row(bestVoxel[c]);
    result.cell = assignToNearest(voxels.centers, result.centers);
  }
  result.uniformityEnergy = 0;
  for (int c = 0; c < K; ++c)
    if (moments[c].count > 0)
      result.uniformityEnergy +=
          0.5 * (result.centers.row(c).cast<double>().transpose() - moments[c].mean).squaredNorm();
  report(progress, 1.0, "sampling");
  return result;
}

}  // namespace tvm
