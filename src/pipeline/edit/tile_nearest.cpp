#include "pipeline/edit/tile_nearest.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace tvm {
namespace {

// Bounds are widened by this relative margin, so float rounding near a bound can never drop
// a center that brute force would keep.
constexpr float kWiden = 1.0f + 1e-4f;
// Up to this many candidates within a query's bound are ranked by counting (m² branch-free
// comparisons) rather than by insertion (data-dependent branches).
constexpr int kRankLimit = 48;

// Squared distances from q to the n candidates, computed exactly as CenterGrid does (q − p,
// then x² + y² + z² left to right), so equal inputs give equal bits; this loop vectorizes.
void squaredDistances(const float* q, const float* xs, const float* ys, const float* zs, int n,
                      float* out) {
  const float qx = q[0], qy = q[1], qz = q[2];
  for (int j = 0; j < n; ++j) {
    const float dx = qx - xs[j], dy = qy - ys[j], dz = qz - zs[j];
    out[j] = dx * dx + dy * dy + dz * dz;
  }
}

// The positions j of the candidates with d2[j] ≤ bound, ascending, into `kept`, four at a
// time; returns how many.
int gatherWithin(const float* d2, int n, float bound, int32_t* kept) {
  int m = 0;
  int j = 0;
#if defined(__SSE2__)
  const __m128 limit = _mm_set1_ps(bound);
  for (; j + 4 <= n; j += 4) {
    int mask = _mm_movemask_ps(_mm_cmple_ps(_mm_loadu_ps(d2 + j), limit));
    while (mask) {
      kept[m++] = j + __builtin_ctz(mask);
      mask &= mask - 1;
    }
  }
#endif
  for (; j < n; ++j) {
    kept[m] = j;
    m += d2[j] <= bound ? 1 : 0;
  }
  return m;
}

// The k nearest of the m ≤ kRankLimit kept candidates in (distance, index) order, into ids,
// d2 and their positions into slot: each one's rank by counting the ones before it, without
// data-dependent branches (the inner loop vectorizes). Returns how many.
int rankByCounting(const int32_t* kept, int m, const float* out, const int32_t* candidates, int k,
                   int32_t* ids, float* d2, int32_t* slot) {
  float sd[kRankLimit];
  int32_t sid[kRankLimit];
  for (int s = 0; s < m; ++s) {
    sd[s] = out[kept[s]];
    sid[s] = candidates[kept[s]];
  }
  for (int s = 0; s < m; ++s) {
    const float d = sd[s];
    const int32_t index = sid[s];
    int rank = 0;
    for (int t = 0; t < m; ++t)
      rank += (sd[t] < d) | ((sd[t] == d) & (sid[t] < index));
    if (rank < k) {
      d2[rank] = d;
      ids[rank] = index;
      slot[rank] = kept[s];
    }
  }
  return std::min(m, k);
}

// The same for many kept candidates, by insertion.
int rankByInsertion(const int32_t* kept, int m, const float* out, const int32_t* candidates, int k,
                    int32_t* ids, float* d2, int32_t* slot) {
  int count = 0;
  for (int s = 0; s < m; ++s) {
    const int at0 = kept[s];
    const float d = out[at0];
    const int32_t index = candidates[at0];
    if (count == k && (d > d2[k - 1] || (d == d2[k - 1] && index > ids[k - 1]))) continue;
    int at = count < k ? count++ : k - 1;
    while (at > 0 && (d < d2[at - 1] || (d == d2[at - 1] && index < ids[at - 1]))) {
      d2[at] = d2[at - 1];
      ids[at] = ids[at - 1];
      slot[at] = slot[at - 1];
      --at;
    }
    d2[at] = d;
    ids[at] = index;
    slot[at] = at0;
  }
  return count;
}

}  // namespace

void TileNearest::prepare(const CenterGrid& grid, const Eigen::Vector3f& lo,
                          const Eigen::Vector3f& hi, int k) {
  grid_ = &grid;
  k_ = std::min({k, grid.size(), kMaxK});
  haveLast_ = false;
  mid_ = 0.5f * (lo + hi);
  halfDiagonal_ = 0.5f * (hi - lo).norm();
  id_.resize(k_);
  d2_.resize(k_);
  // The k nearest of the middle come first: a query's first k distances then already bound
  // its k-th nearest tightly (the triangle inequality makes them no worse than the reach
  // bound), and that bound rejects most of the other candidates.
  const int n0 = grid.nearest(mid_.data(), k_, id_.data(), d2_.data());
  if (k_ < grid.size()) {
    reach_ = std::sqrt(d2_[n0 - 1]);
    seen_.resize(grid.size());
    for (int32_t c : id_)
      seen_[c] = 1;
    grid.pointsNear(lo.data(), hi.data(), (reach_ + halfDiagonal_) * kWiden, id_);
    size_t kept = static_cast<size_t>(k_);
    for (size_t j = kept; j < id_.size(); ++j)
      if (!seen_[id_[j]]) id_[kept++] = id_[j];
    id_.resize(kept);
    for (int j = 0; j < k_; ++j)
      seen_[id_[j]] = 0;
  } else {
    // No more centers than wanted: all of them, at any distance.
    reach_ = std::numeric_limits<float>::infinity();
  }
  const size_t n = id_.size();
  x_.resize(n);
  y_.resize(n);
  z_.resize(n);
  d2_.resize(n);
  survivors_.resize(n);
  for (size_t j = 0; j < n; ++j) {
    const float* p = grid.position(id_[j]);
    x_[j] = p[0];
    y_[j] = p[1];
    z_[j] = p[2];
  }
}

int TileNearest::nearest(const float* q, int32_t* ids, float* d2) {
  const int k = k_;
  if (k <= 0) return 0;
  const float dx0 = q[0] - mid_.x(), dy0 = q[1] - mid_.y(), dz0 = q[2] - mid_.z();
  if (dx0 * dx0 + dy0 * dy0 + dz0 * dz0 > halfDiagonal_ * halfDiagonal_ * (kWiden * kWiden))
    return grid_->nearest(q, k, ids, d2);
  const int n = static_cast<int>(id_.size());
  float* out = d2_.data();
  squaredDistances(q, x_.data(), y_.data(), z_.data(), n, out);
  // Any k candidates bound the k-th nearest distance from above: the middle's k nearest
  // (listed first) and the previous query's answer (a neighbouring vertex, usually much
  // tighter). Only candidates within that bound can be among the k nearest; they are
  // gathered, then ranked.
  float bound = out[0];
  for (int j = 1; j < k; ++j)
    bound = std::max(bound, out[j]);
  if (haveLast_) {
    float last = out[last_[0]];
    for (int i = 1; i < k; ++i)
      last = std::max(last, out[last_[i]]);
    bound = std::min(bound, last);
  }
  int32_t* kept = survivors_.data();
  const int m = gatherWithin(out, n, bound, kept);
  int32_t slot[kMaxK];
  // Few left is the usual case.
  const int count = m <= kRankLimit ? rankByCounting(kept, m, out, id_.data(), k, ids, d2, slot)
                                    : rankByInsertion(kept, m, out, id_.data(), k, ids, d2, slot);
  std::copy_n(slot, count, last_);
  haveLast_ = count == k;
  return count;
}

void TileNearest::flaggedSlots(std::span<const char> flags, std::vector<int32_t>& out) const {
  out.clear();
  for (size_t j = 0; j < id_.size(); ++j)
    if (flags[id_[j]]) out.push_back(static_cast<int32_t>(j));
}

bool TileNearest::mayReach(const float* q, std::span<const int32_t> candidates) const {
  if (candidates.empty()) return false;
  auto d2 = [&](int j) {
    const float dx = q[0] - x_[j], dy = q[1] - y_[j], dz = q[2] - z_[j];
    return dx * dx + dy * dy + dz * dz;
  };
  float bound = d2(0);
  for (int j = 1; j < k_; ++j)
    bound = std::max(bound, d2(j));
  bound *= kWiden * kWiden;
  for (int32_t j : candidates)
    if (d2(j) <= bound) return true;
  return false;
}

}  // namespace tvm
