#include "pipeline/track/voxel_cells.h"

#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>

#include "pipeline/edit/point_index.h"

namespace tvm {

VoxelSet voxelSetOf(const VoxelGrid& grid) {
  VoxelSet set;
  set.spec = grid.spec();
  set.coords = grid.occupiedVoxels();
  set.centers = grid.occupiedCenters();
  return set;
}

std::vector<int32_t> assignToNearest(const Points& voxelCenters, const Points& centers) {
  std::vector<int32_t> cell(static_cast<size_t>(voxelCenters.rows()), -1);
  if (centers.rows() == 0) return cell;
  const PointIndex index(centers);
  tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, voxelCenters.rows(), 4096),
                    [&](const tbb::blocked_range<Eigen::Index>& range) {
                      int32_t nearest;
                      float d2;
                      for (Eigen::Index v = range.begin(); v < range.end(); ++v) {
                        index.nearest(voxelCenters.row(v).data(), 1, &nearest, &d2);
                        cell[v] = nearest;
                      }
                    });
  return cell;
}

IncrementalAssignment::IncrementalAssignment(const Points& voxelCenters)
    : voxels_(&voxelCenters),
      cell_(static_cast<size_t>(voxelCenters.rows()), -1),
      upper_(cell_.size(), 0.0f),
      lower_(cell_.size(), -1.0f) {}

const std::vector<int32_t>& IncrementalAssignment::update(const Points& centers) {
  const Eigen::Index K = centers.rows();
  // How far each center moved since the last call; everything is stale on a count change.
  std::vector<float> moved(static_cast<size_t>(K), INFINITY);
  float maxMove = INFINITY;
  if (previous_.rows() == K) {
    maxMove = 0;
    for (Eigen::Index c = 0; c < K; ++c) {
      // Rounded up a little so float bounds stay bounds.
      moved[c] = (centers.row(c) - previous_.row(c)).norm() * (1 + 1e-5f) + 1e-7f;
      maxMove = std::max(maxMove, moved[c]);
    }
  }
  previous_ = centers;
  if (K == 0) return cell_;
  const PointIndex index(centers);
  const int k = K >= 2 ? 2 : 1;
  std::atomic<int64_t> queried{0};
  tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, voxels_->rows(), 4096),
                    [&](const tbb::blocked_range<Eigen::Index>& range) {
                      int64_t count = 0;
                      for (Eigen::Index v = range.begin(); v < range.end(); ++v) {
                        if (cell_[v] >= 0 && std::isfinite(maxMove)) {
                          upper_[v] += moved[cell_[v]];
                          lower_[v] -= maxMove;
                          if (upper_[v] < lower_[v]) continue;
                        }
                        int32_t ids[2];
                        float d2[2];
                        index.nearest(voxels_->row(v).data(), k, ids, d2);
                        cell_[v] = ids[0];
                        upper_[v] = std::sqrt(d2[0]) * (1 + 1e-6f);
                        lower_[v] = k == 2 ? std::sqrt(d2[1]) * (1 - 1e-6f) : INFINITY;
                        ++count;
                      }
                      queried += count;
                    });
  lastQueried_ = queried;
  return cell_;
}

std::vector<CellMoments> cellMoments(const VoxelSet& voxels, const std::vector<int32_t>& cell,
                                     int cellCount, bool withSecond) {
  // Integer sums of coordinates (9 numbers: 3 first, 6 second) per cell.
  using Sums = std::vector<std::array<int64_t, 10>>;
  tbb::combinable<Sums> partial([&] { return Sums(static_cast<size_t>(cellCount)); });
  tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, voxels.coords.rows(), 8192),
                    [&](const tbb::blocked_range<Eigen::Index>& range) {
                      Sums& sums = partial.local();
                      for (Eigen::Index v = range.begin(); v < range.end(); ++v) {
                        const int32_t c = cell[v];
                        if (c < 0) continue;
                        const int64_t x = voxels.coords(v, 0), y = voxels.coords(v, 1),
                                      z = voxels.coords(v, 2);
                        auto& s = sums[c];
                        s[0] += 1;
                        s[1] += x, s[2] += y, s[3] += z;
                        if (withSecond) {
                          s[4] += x * x, s[5] += y * y, s[6] += z * z;
                          s[7] += x * y, s[8] += x * z, s[9] += y * z;
                        }
                      }
                    });
  Sums total(static_cast<size_t>(cellCount));
  partial.combine_each([&](const Sums& sums) {
    for (size_t c = 0; c < total.size(); ++c)
      for (int k = 0; k < 10; ++k)
        total[c][k] += sums[c][k];
  });
  std::vector<CellMoments> moments(static_cast<size_t>(cellCount));
  const double a = voxels.spec.voxelSize;
  // World position v = o + a (g + ½) for integer coordinates g.
  const Eigen::Vector3d shift = voxels.spec.origin + Eigen::Vector3d::Constant(0.5 * a);
  for (size_t c = 0; c < total.size(); ++c) {
    const auto& s = total[c];
    CellMoments& m = moments[c];
    m.count = s[0];
    if (m.count == 0) continue;
    const double n = static_cast<double>(s[0]);
    const Eigen::Vector3d g(s[1] / n, s[2] / n, s[3] / n);
    m.mean = shift + a * g;
    if (withSecond) {
      Eigen::Matrix3d gg;
      gg << s[4] / n, s[7] / n, s[8] / n, s[7] / n, s[5] / n, s[9] / n, s[8] / n, s[9] / n,
          s[6] / n;
      // E[(s + a g)(s + a g)ᵀ] = s sᵀ + a (s E[g]ᵀ + E[g] sᵀ) + a² E[g gᵀ].
      m.second = shift * shift.transpose() + a * (shift * g.transpose() + g * shift.transpose()) +
                 a * a * gg;
    }
  }
  return moments;
}

}  // namespace tvm
