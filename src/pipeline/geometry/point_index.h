#pragma once
// A k-d tree over a fixed set of points (nanoflann), for k-nearest-neighbour queries. The
// points are referenced, not copied: they must outlive the index and not change.
#include <cstdint>
#include <memory>

#include "pipeline/model/geometry.h"

namespace tvm {

class PointIndex {
 public:
  explicit PointIndex(const Points& points);
  ~PointIndex();
  PointIndex(const PointIndex&) = delete;
  PointIndex& operator=(const PointIndex&) = delete;

  int size() const { return static_cast<int>(points_->rows()); }
  // The min(k, size()) nearest points to `query`, nearest first: indices and squared
  // distances into arrays of at least k entries. Returns how many were found. Thread-safe.
  int nearest(const float* query, int k, int32_t* indices, float* squaredDistances) const;

 private:
  struct Tree;
  const Points* points_;
  std::unique_ptr<Tree> tree_;
};

}  // namespace tvm
