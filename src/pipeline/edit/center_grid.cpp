#include "pipeline/edit/center_grid.h"

#include <algorithm>
#include <cmath>

namespace tvm {
namespace {

// Points per occupied cell the grid aims at: a k = 8 query then finds its neighbours in the
// first one or two rings of cells (measured on a generated humanoid frame: 5–12 are within
// 3 % of each other and ~10 % faster than 2.5, 1 is 25 % slower).
constexpr double kOccupancy = 8.0;
// A bound is only trusted with this relative margin, so float rounding of distances near the
// bound can never drop a point that brute force would keep.
constexpr float kMargin = 1.0f - 1e-5f;

// Inserts (d, index) into the k-best list sorted by distance, ties by index (the order that
// makes a query's answer independent of how the grid was walked).
inline void insertByDistance(float d, int32_t index, int k, int& count, int32_t* ids, float* d2) {
  int at = count < k ? count++ : k - 1;
  while (at > 0 && (d < d2[at - 1] || (d == d2[at - 1] && index < ids[at - 1]))) {
    d2[at] = d2[at - 1];
    ids[at] = ids[at - 1];
    --at;
  }
  d2[at] = d;
  ids[at] = index;
}

}  // namespace

CenterGrid::CenterGrid(const Points& points) : positions_(points) {
  const Eigen::Index n = points.rows();
  const Eigen::Vector3f lo = points.colwise().minCoeff().transpose();
  const Eigen::Vector3f hi = points.colwise().maxCoeff().transpose();
  const Eigen::Vector3f extent = (hi - lo).cwiseMax(1e-3f * std::max(1e-30f, (hi - lo).maxCoeff()));
  origin_ = lo;

  auto cellOf = [&](float value, int axis) {
    return std::clamp(static_cast<int>(std::floor((value - origin_[axis]) * inverse_)), 0,
                      dims_[axis] - 1);
  };
  auto setCell = [&](double size) {
    cell_ = static_cast<float>(size);
    inverse_ = 1.0f / cell_;
    for (int a = 0; a < 3; ++a)
      dims_[a] = std::max(1, static_cast<int>(extent[a] * inverse_) + 1);
  };
  auto cellIndex = [&](const float* p) {
    return cellOf(p[0], 0) + dims_[0] * (cellOf(p[1], 1) + dims_[1] * cellOf(p[2], 2));
  };

  // First guess: as if the points filled their bounding box; then correct by the occupancy
  // actually seen (points on a body fill a fraction of the box), assuming volumetric spread.
  setCell(std::cbrt(static_cast<double>(extent.prod()) / static_cast<double>(n)));
  {
    std::vector<int32_t> keys(n);
    for (Eigen::Index i = 0; i < n; ++i)
      keys[i] = cellIndex(points.row(i).data());
    std::sort(keys.begin(), keys.end());
    const double occupied =
        static_cast<double>(std::unique(keys.begin(), keys.end()) - keys.begin());
    setCell(cell_ * std::cbrt(kOccupancy * occupied / static_cast<double>(n)));
  }
  // Keep the cell array small whatever the shape.
  while (static_cast<double>(dims_[0]) * dims_[1] * dims_[2] > 16.0 * static_cast<double>(n) + 64)
    setCell(cell_ * 1.25);

  const int cells = dims_[0] * dims_[1] * dims_[2];
  starts_.assign(cells + 1, 0);
  std::vector<int32_t> key(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    key[i] = cellIndex(points.row(i).data());
    ++starts_[key[i] + 1];
  }
  for (int c = 0; c < cells; ++c)
    starts_[c + 1] += starts_[c];
  entries_.resize(n);
  std::vector<int32_t> fill(starts_.begin(), starts_.end() - 1);
  for (Eigen::Index i = 0; i < n; ++i)
    entries_[fill[key[i]]++] = {points(i, 0), points(i, 1), points(i, 2), static_cast<int32_t>(i)};
}

int CenterGrid::nearest(const float* q, int k, int32_t* ids, float* d2) const {
  k = std::min(k, size());
  if (k <= 0) return 0;
  int home[3];
  for (int a = 0; a < 3; ++a)
    home[a] =
        std::clamp(static_cast<int>(std::floor((q[a] - origin_[a]) * inverse_)), 0, dims_[a] - 1);
  int count = 0;
  auto worse = [&](float d, int32_t i) {  // (d, i) does not beat the current k-th
    return count == k && (d > d2[k - 1] || (d == d2[k - 1] && i >= ids[k - 1]));
  };
  auto gap = [&](int cell, int axis) {  // distance from q to a cell's slab along an axis
    const float low = origin_[axis] + static_cast<float>(cell) * cell_;
    return std::max({0.0f, low - q[axis], q[axis] - (low + cell_)});
  };
  auto scan = [&](int cx, int cy, int cz) {
    if (count == k) {
      const float gx = gap(cx, 0), gy = gap(cy, 1), gz = gap(cz, 2);
      if ((gx * gx + gy * gy + gz * gz) * kMargin > d2[k - 1]) return;
    }
    const int c = cx + dims_[0] * (cy + dims_[1] * cz);
    for (int e = starts_[c]; e < starts_[c + 1]; ++e) {
      const Entry& p = entries_[e];
      const float dx = q[0] - p.x, dy = q[1] - p.y, dz = q[2] - p.z;
      const float d = dx * dx + dy * dy + dz * dz;
      if (worse(d, p.index)) continue;
      insertByDistance(d, p.index, k, count, ids, d2);
    }
  };

  for (int r = 0;; ++r) {
    const int z0 = std::max(0, home[2] - r), z1 = std::min(dims_[2] - 1, home[2] + r);
    const int y0 = std::max(0, home[1] - r), y1 = std::min(dims_[1] - 1, home[1] + r);
    const int x0 = std::max(0, home[0] - r), x1 = std::min(dims_[0] - 1, home[0] + r);
    for (int z = z0; z <= z1; ++z) {
      const bool zShell = std::abs(z - home[2]) == r;
      for (int y = y0; y <= y1; ++y) {
        if (zShell || std::abs(y - home[1]) == r) {
          for (int x = x0; x <= x1; ++x)
            scan(x, y, z);
        } else {
          if (home[0] - r >= 0) scan(home[0] - r, y, z);
          if (r > 0 && home[0] + r < dims_[0]) scan(home[0] + r, y, z);
        }
      }
    }
    // Every point not visited yet lies beyond a side of the visited box that is not the
    // grid's own boundary: the nearest such side bounds their distance from below.
    float bound = std::numeric_limits<float>::infinity();
    bool more = false;
    for (int a = 0; a < 3; ++a) {
      if (home[a] - r > 0) {
        more = true;
        bound = std::min(bound, q[a] - (origin_[a] + static_cast<float>(home[a] - r) * cell_));
      }
      if (home[a] + r < dims_[a] - 1) {
        more = true;
        bound = std::min(bound, origin_[a] + static_cast<float>(home[a] + r + 1) * cell_ - q[a]);
      }
    }
    if (!more) break;
    bound = std::max(bound, 0.0f);
    if (count == k && bound * bound * kMargin > d2[k - 1]) break;
  }
  return count;
}

}  // namespace tvm

namespace tvm {

int CenterGrid::nearest(const float* q, int k, int32_t* ids, float* d2,
                        std::span<const int32_t> hint) const {
  k = std::min(k, size());
  if (k <= 0) return 0;
  if (static_cast<int>(hint.size()) < k) return nearest(q, k, ids, d2);
  float bound2 = 0;
  for (int i = 0; i < k; ++i) {
    const float dx = q[0] - positions_(hint[i], 0), dy = q[1] - positions_(hint[i], 1),
                dz = q[2] - positions_(hint[i], 2);
    bound2 = std::max(bound2, dx * dx + dy * dy + dz * dz);
  }
  // Every one of the k nearest is within the hint's farthest distance: only the cells that
  // box touches can hold them (with a margin against rounding).
  const float bound = std::sqrt(bound2) / kMargin + 1e-30f;
  int from[3], to[3];
  int cells = 1;
  for (int a = 0; a < 3; ++a) {
    from[a] = std::clamp(static_cast<int>(std::floor((q[a] - bound - origin_[a]) * inverse_)), 0,
                         dims_[a] - 1);
    to[a] = std::clamp(static_cast<int>(std::floor((q[a] + bound - origin_[a]) * inverse_)), 0,
                       dims_[a] - 1);
    cells *= to[a] - from[a] + 1;
  }
  if (cells > 125) return nearest(q, k, ids, d2);  // the hint was far: rings do better
  const float accept = bound * bound;
  int count = 0;
  for (int z = from[2]; z <= to[2]; ++z) {
    const float lz = origin_[2] + static_cast<float>(z) * cell_;
    const float gz = std::max({0.0f, lz - q[2], q[2] - (lz + cell_)});
    for (int y = from[1]; y <= to[1]; ++y) {
      const float ly = origin_[1] + static_cast<float>(y) * cell_;
      const float gy = std::max({0.0f, ly - q[1], q[1] - (ly + cell_)});
      const float gyz = gy * gy + gz * gz;
      const int row = dims_[0] * (y + dims_[1] * z);
      for (int x = from[0]; x <= to[0]; ++x) {
        const float lx = origin_[0] + static_cast<float>(x) * cell_;
        const float gx = std::max({0.0f, lx - q[0], q[0] - (lx + cell_)});
        const float worst = count == k ? d2[k - 1] : accept;
        if ((gx * gx + gyz) * kMargin > worst) continue;
        const int c = x + row;
        for (int e = starts_[c]; e < starts_[c + 1]; ++e) {
          const Entry& p = entries_[e];
          const float dx = q[0] - p.x, dy = q[1] - p.y, dz = q[2] - p.z;
          const float d = dx * dx + dy * dy + dz * dz;
          if (count == k) {
            if (d > d2[k - 1] || (d == d2[k - 1] && p.index >= ids[k - 1])) continue;
          } else if (d > accept) {
            continue;
          }
          insertByDistance(d, p.index, k, count, ids, d2);
        }
      }
    }
  }
  if (count < k) return nearest(q, k, ids, d2);  // rounding left the hint short
  return count;
}

void CenterGrid::pointsNear(const float* lo, const float* hi, float radius,
                            std::vector<int32_t>& out) const {
  int from[3], to[3];
  for (int a = 0; a < 3; ++a) {
    from[a] = std::clamp(static_cast<int>(std::floor((lo[a] - radius - origin_[a]) * inverse_)), 0,
                         dims_[a] - 1);
    to[a] = std::clamp(static_cast<int>(std::floor((hi[a] + radius - origin_[a]) * inverse_)), 0,
                       dims_[a] - 1);
  }
  const float r2 = radius * radius;
  for (int z = from[2]; z <= to[2]; ++z)
    for (int y = from[1]; y <= to[1]; ++y) {
      const int row = dims_[0] * (y + dims_[1] * z);
      for (int e = starts_[from[0] + row]; e < starts_[to[0] + row + 1]; ++e) {
        const Entry& p = entries_[e];
        const float gx = std::max({0.0f, lo[0] - p.x, p.x - hi[0]});
        const float gy = std::max({0.0f, lo[1] - p.y, p.y - hi[1]});
        const float gz = std::max({0.0f, lo[2] - p.z, p.z - hi[2]});
        if ((gx * gx + gy * gy + gz * gz) * kMargin <= r2) out.push_back(p.index);
      }
    }
}

}  // namespace tvm
