#pragma once
// A uniform grid over a fixed set of points (the centers of one frame) for exact k-nearest
// queries, faster than a k-d tree for the binding's many small queries: the cell size is
// tuned to the points' spacing, so a query visits a few dozen cells in rings around its own
// and stops as soon as no unvisited cell can hold a nearer point. Ties are broken by index,
// so the answer does not depend on the order points or queries are visited in.
#include <cstdint>
#include <span>
#include <vector>

#include "pipeline/model/geometry.h"

namespace tvm {

class CenterGrid {
 public:
  // Copies what it needs of `points` (#P × 3, P ≥ 1).
  explicit CenterGrid(const Points& points);

  int size() const { return static_cast<int>(entries_.size()); }
  float cellSize() const { return cell_; }
  // The min(k, size()) nearest points to `query` by (squared distance, index), nearest first,
  // into arrays of at least k entries. Returns how many were found. Thread-safe.
  int nearest(const float* query, int k, int32_t* indices, float* squaredDistances) const;
  // The same answer, faster when `hint` lists k points near the query (e.g. the previous
  // query's answer, for queries in spatially coherent order): their farthest distance bounds
  // the search to a small box. A poor or short hint falls back to the search above.
  int nearest(const float* query, int k, int32_t* indices, float* squaredDistances,
              std::span<const int32_t> hint) const;

  // Appends to `out` every point whose distance to the box [lo, hi] is at most `radius`
  // (and possibly a few slightly farther: callers filter by exact distance), in any order.
  void pointsNear(const float* lo, const float* hi, float radius, std::vector<int32_t>& out) const;
  const float* position(int32_t index) const { return positions_.row(index).data(); }

  size_t memoryBytes() const {
    return entries_.size() * sizeof(Entry) + starts_.size() * 4 + positions_.size() * 4;
  }

 private:
  struct Entry {
    float x, y, z;
    int32_t index;
  };
  std::vector<Entry> entries_;   // sorted by cell
  std::vector<int32_t> starts_;  // per cell (x fastest), + 1
  Points positions_;             // by index, for hints
  Eigen::Vector3f origin_;
  float cell_ = 1, inverse_ = 1;
  int dims_[3] = {1, 1, 1};
};

}  // namespace tvm
