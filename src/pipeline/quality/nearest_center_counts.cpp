#include "pipeline/quality/nearest_center_counts.h"

#include <emmintrin.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "pipeline/quality/center_buckets.h"

namespace tvm {

namespace {

constexpr int kBlock = 4;               // voxels per block side
constexpr float kSlack = 1.0f + 1e-5f;  // float bounds against the float distances' rounding

struct Counter {
  const CenterBuckets buckets;
  std::vector<float> xs, ys, zs;  // voxel centres per axis, as occupiedCenters rounds them
  std::vector<int64_t> counts;
  // The block's candidates (positions in the buckets' arrays, by center index).
  std::vector<int32_t> candidate;
  std::vector<float> cx, cy, cz;

  Counter(const VoxelGrid& grid, const Points& c, float bucketSize)
      : buckets(c, bucketSize, 1024), counts(static_cast<size_t>(c.rows()), 0) {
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

  // The least squared distance from a center to the box's farthest corner, over the centers
  // of the buckets within `reach` of it (infinity when there are none).
  float farBound(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, float reach, bool& all) {
    const CenterBuckets& b = buckets;
    float bound = std::numeric_limits<float>::infinity();
    all = b.forEachSpan(lo.array() - reach, hi.array() + reach, [&](int32_t s, int32_t e) {
      for (int32_t n = s; n < e; ++n) {
        const float ex = std::max(std::abs(b.x[n] - lo.x()), std::abs(b.x[n] - hi.x()));
        const float ey = std::max(std::abs(b.y[n] - lo.y()), std::abs(b.y[n] - hi.y()));
        const float ez = std::max(std::abs(b.z[n] - lo.z()), std::abs(b.z[n] - hi.z()));
        bound = std::min(bound, ex * ex + ey * ey + ez * ez);
      }
    });
    return bound;
  }

  // The centers that can be nearest to a point of the box [lo, hi]: nearer to it than the
  // bound on the nearest center's distance.
  void findCandidates(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
    const CenterBuckets& b = buckets;
    float reach = b.size, bound;
    for (bool all = false;; reach = reach > 0 ? 2 * reach : 1) {
      bound = farBound(lo, hi, reach, all);
      if (bound < std::numeric_limits<float>::infinity() || all || !std::isfinite(reach)) break;
    }
    bound *= kSlack;
    const float r = std::sqrt(bound) * kSlack;
    size_t found = 0;
    b.forEachSpan(lo.array() - r, hi.array() + r, [&](int32_t s, int32_t e) {
      if (candidate.size() < found + static_cast<size_t>(e - s))
        candidate.resize(2 * (found + e - s));
      for (int32_t n = s; n < e; ++n) {
        const float dx = std::max(std::max(lo.x() - b.x[n], b.x[n] - hi.x()), 0.0f);
        const float dy = std::max(std::max(lo.y() - b.y[n], b.y[n] - hi.y()), 0.0f);
        const float dz = std::max(std::max(lo.z() - b.z[n], b.z[n] - hi.z()), 0.0f);
        // Without a branch: about a third pass, which a branch would mispredict.
        candidate[found] = n;
        found += dx * dx + dy * dy + dz * dz <= bound;
      }
    });
    // None only when distances are not numbers (a center at NaN): any center keeps the
    // voxels counted.
    if (found == 0) candidate[found++] = 0;
    candidate.resize(found);
    // By index, so that the first of equal distances is the lower index.
    std::sort(candidate.begin(), candidate.end(),
              [&](int32_t a, int32_t c) { return b.id[a] < b.id[c]; });
    // Padded to whole registers with centers at infinity, which are never nearest.
    const size_t padded = (candidate.size() + 3) / 4 * 4;
    const float far = std::numeric_limits<float>::infinity();
    cx.assign(padded, far), cy.assign(padded, far), cz.assign(padded, far);
    for (size_t k = 0; k < candidate.size(); ++k)
      cx[k] = b.x[candidate[k]], cy[k] = b.y[candidate[k]], cz[k] = b.z[candidate[k]];
  }

  // Voxels (i, j, za..zb−1) of one column (at most kBlock) against the block's candidates,
  // four candidates side by side in an SSE register (the candidates padded to a multiple of
  // four with centers at infinity). Every lane computes what the scalar sum would, so the
  // result is the same; each lane keeps its strictly nearest, the first of equals, and the
  // lanes are merged by (distance, index).
  void countColumn(int i, int j, int za, int zb) {
    const __m128 x = _mm_set1_ps(xs[i]), y = _mm_set1_ps(ys[j]);
    const size_t n = cx.size();  // a multiple of 4
    __m128 best[kBlock];
    __m128i winner[kBlock];
    for (int v = 0; v < kBlock; ++v) {
      best[v] = _mm_set1_ps(std::numeric_limits<float>::infinity());
      winner[v] = _mm_setzero_si128();
    }
    __m128i index = _mm_setr_epi32(0, 1, 2, 3);
    const int count = zb - za;
    for (size_t k = 0; k < n; k += 4) {
      const __m128 dx = _mm_sub_ps(x, _mm_loadu_ps(&cx[k]));
      const __m128 dy = _mm_sub_ps(y, _mm_loadu_ps(&cy[k]));
      // As nanoflann sums: x², then y², then z².
      const __m128 rxy = _mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy));
      const __m128 cz4 = _mm_loadu_ps(&cz[k]);
      for (int v = 0; v < count; ++v) {
        const __m128 dz = _mm_sub_ps(_mm_set1_ps(zs[za + v]), cz4);
        const __m128 d = _mm_add_ps(rxy, _mm_mul_ps(dz, dz));
        const __m128i nearer = _mm_castps_si128(_mm_cmplt_ps(d, best[v]));
        best[v] = _mm_min_ps(d, best[v]);
        winner[v] = _mm_or_si128(_mm_and_si128(nearer, index), _mm_andnot_si128(nearer, winner[v]));
      }
      index = _mm_add_epi32(index, _mm_set1_epi32(4));
    }
    for (int v = 0; v < count; ++v) {
      alignas(16) float d[4];
      alignas(16) int32_t w[4];
      _mm_store_ps(d, best[v]);
      _mm_store_si128(reinterpret_cast<__m128i*>(w), winner[v]);
      int lane = 0;
      for (int l = 1; l < 4; ++l)
        if (d[l] < d[lane] || (d[l] == d[lane] && w[l] < w[lane])) lane = l;
      ++counts[buckets.id[candidate[w[lane]]]];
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
  Counter counter(grid, centers,
                  static_cast<float>(s.voxelSize * std::max(2.0, std::cbrt(perCenter))));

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
        const Eigen::Vector3f wlo(counter.xs[lo.x()], counter.ys[lo.y()], counter.zs[lo.z()]);
        const Eigen::Vector3f whi(counter.xs[hi.x()], counter.ys[hi.y()], counter.zs[hi.z()]);
        counter.findCandidates(wlo, whi);
        forEachPiece([&](int i, int j, int a, int b) { counter.countColumn(i, j, a, b); });
      }
    }
  return std::move(counter.counts);
}

}  // namespace tvm
