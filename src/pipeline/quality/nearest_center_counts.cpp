#include "pipeline/quality/nearest_center_counts.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace tvm {

namespace {

constexpr int kBlock = 4;              // voxels per block side
constexpr double kSlack = 1.0 + 1e-5;  // double bounds against float distances

// The centers bucketed on a regular grid over their bounding box, ids ascending per bucket.
struct CenterBuckets {
  Eigen::Vector3d lo;
  double size = 1;
  Eigen::Vector3i dims = Eigen::Vector3i::Ones();
  std::vector<int32_t> start, ids;

  CenterBuckets(const Points& centers, double bucketSize) : size(bucketSize) {
    const Eigen::Index K = centers.rows();
    lo = centers.colwise().minCoeff().cast<double>().transpose();
    const Eigen::Vector3d hi = centers.colwise().maxCoeff().cast<double>().transpose();
    for (int a = 0; a < 3; ++a)
      dims[a] = std::clamp(static_cast<int>((hi[a] - lo[a]) / size) + 1, 1, 1024);
    std::vector<int32_t> bucket(static_cast<size_t>(K));
    start.assign(static_cast<size_t>(dims.prod()) + 1, 0);
    for (Eigen::Index c = 0; c < K; ++c) {
      const Eigen::Vector3i b = cell(centers.row(c).cast<double>().transpose());
      bucket[c] = b.x() + dims.x() * (b.y() + dims.y() * b.z());
      ++start[bucket[c] + 1];
    }
    std::partial_sum(start.begin(), start.end(), start.begin());
    ids.resize(static_cast<size_t>(K));
    std::vector<int32_t> fill(start.begin(), start.end() - 1);
    for (Eigen::Index c = 0; c < K; ++c)  // ascending c: ids ascending within a bucket
      ids[fill[bucket[c]]++] = static_cast<int32_t>(c);
  }

  Eigen::Vector3i cell(const Eigen::Vector3d& p) const {
    Eigen::Vector3i b;
    for (int a = 0; a < 3; ++a)
      b[a] = std::clamp(static_cast<int>(std::floor((p[a] - lo[a]) / size)), 0, dims[a] - 1);
    return b;
  }

  // Appends the centers of every bucket meeting the box [from, to]; returns whether those
  // buckets are all there are.
  bool gather(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
              std::vector<int32_t>& out) const {
    const Eigen::Vector3i a = cell(from), b = cell(to);
    for (int z = a.z(); z <= b.z(); ++z)
      for (int y = a.y(); y <= b.y(); ++y)
        for (int x = a.x(); x <= b.x(); ++x) {
          const int k = x + dims.x() * (y + dims.y() * z);
          out.insert(out.end(), ids.begin() + start[k], ids.begin() + start[k + 1]);
        }
    return a == Eigen::Vector3i::Zero() && b == (dims - Eigen::Vector3i::Ones());
  }
};

// Squared distances from p to the nearest and the farthest point of the box [lo, hi].
void boxDistances(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                  double& near, double& far) {
  near = far = 0;
  for (int a = 0; a < 3; ++a) {
    const double below = lo[a] - p[a], above = p[a] - hi[a];
    const double d = std::max({below, above, 0.0});
    const double e = std::max(std::abs(p[a] - lo[a]), std::abs(p[a] - hi[a]));
    near += d * d;
    far += e * e;
  }
}

struct Counter {
  const Points& centers;
  const CenterBuckets buckets;
  std::vector<float> xs, ys, zs;  // voxel centres per axis, as occupiedCenters rounds them
  std::vector<int64_t> counts;
  std::vector<int32_t> gathered, candidates, kept;
  std::vector<float> rxy;

  Counter(const VoxelGrid& grid, const Points& c, double bucketSize)
      : centers(c), buckets(c, bucketSize), counts(static_cast<size_t>(c.rows()), 0) {
    const GridSpec& s = grid.spec();
    const auto axis = [&](int a, std::vector<float>& out) {
      out.resize(static_cast<size_t>(s.dims[a]));
      for (int i = 0; i < s.dims[a]; ++i)
        out[i] = static_cast<float>(s.origin[a] + s.voxelSize * (i + 0.5));
    };
    axis(0, xs);
    axis(1, ys);
    axis(2, zs);
  }

  // The centers that can be nearest to a point of the box [lo, hi], ascending.
  void findCandidates(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    double reach = buckets.size + 0.5 * (hi - lo).norm();
    for (;;) {
      gathered.clear();
      const Eigen::Vector3d r = Eigen::Vector3d::Constant(reach);
      const bool all = buckets.gather(lo - r, hi + r, gathered);
      double bound = std::numeric_limits<double>::infinity();
      for (int32_t c : gathered) {
        double near, far;
        boxDistances(centers.row(c).cast<double>().transpose(), lo, hi, near, far);
        bound = std::min(bound, far);
      }
      // Every center within sqrt(bound) of the box is among the gathered ones.
      if (all || (!gathered.empty() && std::sqrt(bound) * kSlack <= reach)) {
        candidates.clear();
        for (int32_t c : gathered) {
          double near, far;
          boxDistances(centers.row(c).cast<double>().transpose(), lo, hi, near, far);
          if (near <= bound * kSlack) candidates.push_back(c);
        }
        std::sort(candidates.begin(), candidates.end());
        return;
      }
      reach = gathered.empty() ? 2 * reach : std::max(2 * reach, std::sqrt(bound) * kSlack);
    }
  }

  // Voxels (i, j, za..zb−1) of one column against the block's candidates.
  void countColumn(int i, int j, int za, int zb) {
    const float x = xs[i], y = ys[j];
    const double z0 = zs[za], z1 = zs[zb - 1];
    rxy.resize(candidates.size());
    double bound = std::numeric_limits<double>::infinity();
    for (size_t n = 0; n < candidates.size(); ++n) {
      const auto c = centers.row(candidates[n]);
      const float dx = x - c.x(), dy = y - c.y();
      float d = dx * dx;
      d += dy * dy;
      rxy[n] = d;
      const double far = std::max(std::abs(c.z() - z0), std::abs(c.z() - z1));
      bound = std::min(bound, d + far * far);
    }
    kept.clear();
    for (size_t n = 0; n < candidates.size(); ++n) {
      const double cz = centers(candidates[n], 2);
      const double below = std::max({z0 - cz, cz - z1, 0.0});
      if (rxy[n] + below * below <= bound * kSlack) kept.push_back(static_cast<int32_t>(n));
    }
    for (int k = za; k < zb; ++k) {
      const float z = zs[k];
      float best = std::numeric_limits<float>::infinity();
      int32_t winner = -1;
      for (int32_t n : kept) {  // ascending index: the first of equal distances wins
        const float dz = z - centers(candidates[n], 2);
        const float d = rxy[n] + dz * dz;
        if (d < best) best = d, winner = n;
      }
      ++counts[candidates[winner]];
    }
  }
};

}  // namespace

std::vector<int64_t> nearestCenterCounts(const VoxelGrid& grid, const Points& centers) {
  const Eigen::Index K = centers.rows();
  if (K == 0 || grid.occupiedCount() == 0) return std::vector<int64_t>(static_cast<size_t>(K), 0);
  const GridSpec& s = grid.spec();
  // About one center per bucket where the volume is.
  const double perCenter = static_cast<double>(grid.occupiedCount()) / static_cast<double>(K);
  Counter counter(grid, centers, s.voxelSize * std::max(2.0, std::cbrt(perCenter)));

  // The runs by column, to walk the grid a tile of kBlock × kBlock columns at a time.
  const int nx = s.dims.x(), ny = s.dims.y();
  std::vector<uint32_t> columnStart(static_cast<size_t>(nx) * ny + 1, 0);
  std::vector<ZRun> runs;
  runs.reserve(static_cast<size_t>(grid.runCount()));
  grid.forEachRun([&](int i, int j, const ZRun& run) {
    ++columnStart[static_cast<size_t>(i) + static_cast<size_t>(nx) * j + 1];
    runs.push_back(run);
  });
  std::partial_sum(columnStart.begin(), columnStart.end(), columnStart.begin());

  for (int tj = 0; tj < ny; tj += kBlock)
    for (int ti = 0; ti < nx; ti += kBlock) {
      int zmin = s.dims.z(), zmax = 0;
      for (int j = tj; j < std::min(ny, tj + kBlock); ++j)
        for (int i = ti; i < std::min(nx, ti + kBlock); ++i) {
          const size_t c = static_cast<size_t>(i) + static_cast<size_t>(nx) * j;
          if (columnStart[c] == columnStart[c + 1]) continue;
          zmin = std::min(zmin, runs[columnStart[c]].begin);
          zmax = std::max(zmax, runs[columnStart[c + 1] - 1].end);
        }
      for (int kz = zmin; kz < zmax; kz += kBlock) {
        const int kend = std::min(kz + kBlock, zmax);
        // The block's occupied voxels' box (integer), then its candidates.
        Eigen::Vector3i lo(nx, ny, kend), hi(-1, -1, -1);
        const auto forEachPiece = [&](auto&& f) {
          for (int j = tj; j < std::min(ny, tj + kBlock); ++j)
            for (int i = ti; i < std::min(nx, ti + kBlock); ++i) {
              const size_t c = static_cast<size_t>(i) + static_cast<size_t>(nx) * j;
              for (uint32_t r = columnStart[c]; r < columnStart[c + 1]; ++r) {
                const int a = std::max(runs[r].begin, kz), b = std::min(runs[r].end, kend);
                if (a < b) f(i, j, a, b);
              }
            }
        };
        forEachPiece([&](int i, int j, int a, int b) {
          lo = lo.cwiseMin(Eigen::Vector3i(i, j, a));
          hi = hi.cwiseMax(Eigen::Vector3i(i, j, b - 1));
        });
        if (hi.x() < 0) continue;
        const Eigen::Vector3d wlo(counter.xs[lo.x()], counter.ys[lo.y()], counter.zs[lo.z()]);
        const Eigen::Vector3d whi(counter.xs[hi.x()], counter.ys[hi.y()], counter.zs[hi.z()]);
        counter.findCandidates(wlo, whi);
        forEachPiece([&](int i, int j, int a, int b) { counter.countColumn(i, j, a, b); });
      }
    }
  return std::move(counter.counts);
}

}  // namespace tvm
