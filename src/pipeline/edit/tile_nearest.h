#pragma once
// Exact k-nearest centers for many query points inside one small box (a tile of nearby
// vertices), from one candidate list shared by the whole tile instead of a grid search per
// point. With m the box's middle, h its half diagonal and D the distance from m to its k-th
// nearest center, every point q of the box has its k nearest within D + |q − m| (the k
// nearest of m are that close to q), so no center farther than D + h from the box can be
// among them. A query is then a brute-force pass over that short list, stored contiguously
// (vectorized distances, then a branch-free cut by a k-th-distance bound, then ranking the
// few left). Answers are the same as CenterGrid::nearest's, bit for bit (same distances,
// ties by index).
#include <cstdint>
#include <span>
#include <vector>

#include "pipeline/edit/center_grid.h"

namespace tvm {

class TileNearest {
 public:
  static constexpr int kMaxK = 65;  // the most neighbours a query can ask for
  // Prepares queries for `k` nearest (1 ≤ k ≤ kMaxK) in the box [lo, hi]. Reuses its buffers.
  void prepare(const CenterGrid& grid, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, int k);
  int candidateCount() const { return static_cast<int>(id_.size()); }
  // The min(k, grid size) nearest centers to q by (squared distance, index), as
  // CenterGrid::nearest. A query outside the box falls back to the grid search.
  int nearest(const float* q, int32_t* ids, float* squaredDistances);
  // The candidate slots whose centers are flagged in `flags` (one per center), into `out`.
  void flaggedSlots(std::span<const char> flags, std::vector<int32_t>& out) const;
  // False proves that none of the listed candidate slots is among q's k nearest (each is
  // farther than the middle's k nearest are from q); true: it may be. q inside the box.
  bool mayReach(const float* q, std::span<const int32_t> candidates) const;

 private:
  const CenterGrid* grid_ = nullptr;
  int k_ = 1;
  Eigen::Vector3f mid_;
  float halfDiagonal_ = 0, reach_ = 0;  // reach_: distance from mid_ to its k-th nearest
  std::vector<int32_t> id_;             // candidates, mid_'s k nearest first
  std::vector<float> x_, y_, z_, d2_;   // their coordinates; d2_: per-query scratch
  std::vector<int32_t> survivors_;      // per-query scratch
  std::vector<char> seen_;              // per center, all 0 between calls
  int32_t last_[kMaxK];                 // the previous answer's candidate slots
  bool haveLast_ = false;
};

}  // namespace tvm
