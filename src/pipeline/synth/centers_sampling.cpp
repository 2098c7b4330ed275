#include "pipeline/synth/centers_sampling.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <nanoflann.hpp>
#include <random>

#include "pipeline/model/error.h"

namespace tvm::synth {

namespace {

// nanoflann's view of a Points matrix.
struct PointsAdaptor {
  const Points& points;
  size_t kdtree_get_point_count() const { return static_cast<size_t>(points.rows()); }
  float kdtree_get_pt(size_t i, size_t dim) const { return points(i, dim); }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};
using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, PointsAdaptor>,
                                                 PointsAdaptor, 3>;

// Centers of the rest-pose voxels inside the scene (body and prop), in x-fastest grid order.
Points insideVoxels(const GroundTruth& truth, float h) {
  Eigen::Vector3f lo, hi;
  truth.bounds(kRestFrame, lo, hi);
  const Eigen::Vector3i n = ((hi - lo) / h).array().ceil().cast<int>();
  std::vector<std::vector<Eigen::Vector3f>> slabs(n.z());
  tbb::parallel_for(0, n.z(), [&](int z) {
    for (int y = 0; y < n.y(); ++y)
      for (int x = 0; x < n.x(); ++x) {
        const Eigen::Vector3f p = lo + h * Eigen::Vector3f(x + 0.5f, y + 0.5f, z + 0.5f);
        if (truth.signedDistance(kRestFrame, p) < 0) slabs[z].push_back(p);
      }
  });
  size_t total = 0;
  for (const auto& s : slabs)
    total += s.size();
  Points voxels(total, 3);
  Eigen::Index row = 0;
  for (const auto& s : slabs)
    for (const Eigen::Vector3f& p : s)
      voxels.row(row++) = p.transpose();
  return voxels;
}

// Seeded distinct voxels (partial Fisher–Yates; mt19937_64's sequence is standardised).
Points seedCenters(const Points& voxel, int count, uint64_t seed) {
  const Eigen::Index n = voxel.rows();
  std::mt19937_64 rng(seed);
  std::vector<Eigen::Index> order(n);
  for (Eigen::Index i = 0; i < n; ++i)
    order[i] = i;
  Points centers(count, 3);
  for (int i = 0; i < count; ++i) {
    const Eigen::Index j = i + static_cast<Eigen::Index>(rng() % uint64_t(n - i));
    std::swap(order[i], order[j]);
    centers.row(i) = voxel.row(order[i]);
  }
  return centers;
}

// Every voxel's nearest center, into `owner`.
void assignVoxels(const Points& voxel, const Points& centers, std::vector<int>& owner) {
  PointsAdaptor adaptor{centers};
  Tree tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree.buildIndex();
  tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, voxel.rows(), 1024),
                    [&](const auto& range) {
                      for (Eigen::Index i = range.begin(); i != range.end(); ++i) {
                        uint32_t index = 0;
                        float dist = 0;
                        const float q[3] = {voxel(i, 0), voxel(i, 1), voxel(i, 2)};
                        tree.knnSearch(q, 1, &index, &dist);
                        owner[i] = static_cast<int>(index);
                      }
                    });
}

// Lloyd steps until no center moves by `tolerance` or more (or maxIterations).
void relax(const Points& voxel, Points& centers, int maxIterations, float tolerance,
           std::vector<int>& owner) {
  const Eigen::Index n = voxel.rows();
  const int count = static_cast<int>(centers.rows());
  for (int it = 0; it < maxIterations; ++it) {
    assignVoxels(voxel, centers, owner);
    // Serial sums in voxel order: the result does not depend on the thread count.
    Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(count, 3);
    std::vector<int> cnt(count, 0);
    for (Eigen::Index i = 0; i < n; ++i) {
      sum.row(owner[i]) += voxel.row(i).cast<double>();
      ++cnt[owner[i]];
    }
    float moved = 0;
    for (int c = 0; c < count; ++c) {
      if (cnt[c] == 0) continue;  // an empty cell keeps its center (it sits on a voxel)
      const Eigen::RowVector3f next = (sum.row(c) / cnt[c]).cast<float>();
      moved = std::max(moved, (next - centers.row(c)).norm());
      centers.row(c) = next;
    }
    if (moved < tolerance) break;
  }
}

// Perfect tracking keeps every center inside the body in every frame. A centroid of a bent
// cell, or one in a spot only another part covers once the pose changes (an armpit), can
// fail that: move it to its cell's voxel nearest to the centroid that stays inside (by
// `margin`, or the best there is).
void keepInsideEveryFrame(const GroundTruth& truth, const Points& voxel, float margin,
                          Points& centers, std::vector<int>& owner) {
  const int count = static_cast<int>(centers.rows());
  assignVoxels(voxel, centers, owner);
  std::vector<std::vector<Eigen::Index>> cells(count);
  for (Eigen::Index i = 0; i < voxel.rows(); ++i)
    cells[owner[i]].push_back(i);
  auto worst = [&](const Eigen::Vector3f& restPoint) {
    float d = truth.signedDistance(kRestFrame, restPoint);
    for (int f = 0; f < truth.frameCount(); ++f)
      d = std::max(d, truth.signedDistance(f, mapPoint(truth, kRestFrame, f, restPoint)));
    return d;
  };
  tbb::parallel_for(0, count, [&](int c) {
    const Eigen::Vector3f center = centers.row(c).transpose();
    if (worst(center) < -margin) return;
    std::vector<Eigen::Index>& cell = cells[c];
    std::stable_sort(cell.begin(), cell.end(), [&](Eigen::Index a, Eigen::Index b) {
      return (voxel.row(a) - centers.row(c)).squaredNorm() <
             (voxel.row(b) - centers.row(c)).squaredNorm();
    });
    float best = std::numeric_limits<float>::max();
    for (Eigen::Index v : cell) {
      const float d = worst(voxel.row(v).transpose());
      if (d < best) best = d, centers.row(c) = voxel.row(v);
      if (d < -margin) break;
    }
  });
}

}  // namespace

Points sampleRestCenters(const GroundTruth& truth, const CenterSampling& options) {
  if (options.count <= 0) return Points(0, 3);
  // Voxel size: a coarse count of the volume, then about 40 voxels per center (at least
  // ~30k voxels in all, at most ~1.5M).
  const float coarse = 0.02f;
  const double volume = double(insideVoxels(truth, coarse).rows()) * coarse * coarse * coarse;
  const double voxels = std::clamp(40.0 * options.count, 3e4, 1.5e6);
  const float h = static_cast<float>(std::cbrt(volume / voxels));
  const Points voxel = insideVoxels(truth, h);
  const Eigen::Index n = voxel.rows();
  if (n < options.count)
    throw Error("synth: " + std::to_string(options.count) + " centers requested but the body has " +
                "only " + std::to_string(n) + " inside voxels");
  Points centers = seedCenters(voxel, options.count, options.seed);
  std::vector<int> owner(n);
  relax(voxel, centers, options.maxIterations, options.tolerance * h, owner);
  keepInsideEveryFrame(truth, voxel, 0.25f * h, centers, owner);
  return centers;
}

std::vector<Points> trackCenters(const GroundTruth& truth, const Points& restCenters) {
  std::vector<Points> frames(truth.frameCount());
  for (int f = 0; f < truth.frameCount(); ++f)
    frames[f] = mapPoints(truth, kRestFrame, f, restCenters);
  return frames;
}

}  // namespace tvm::synth
