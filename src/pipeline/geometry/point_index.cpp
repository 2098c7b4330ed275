#include "pipeline/geometry/point_index.h"

#include <nanoflann.hpp>

namespace tvm {
namespace {

// nanoflann's view of a Points matrix.
struct Adaptor {
  const Points* points;
  size_t kdtree_get_point_count() const { return static_cast<size_t>(points->rows()); }
  float kdtree_get_pt(size_t i, size_t dim) const {
    return (*points)(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(dim));
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using Kd = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Adaptor>,
                                               Adaptor, 3, int32_t>;

}  // namespace

struct PointIndex::Tree {
  Adaptor adaptor;
  Kd kd;
  explicit Tree(const Points& p) : adaptor{&p}, kd(3, adaptor, {10}) { kd.buildIndex(); }
};

PointIndex::PointIndex(const Points& points)
    : points_(&points), tree_(std::make_unique<Tree>(points)) {}

PointIndex::~PointIndex() = default;

int PointIndex::nearest(const float* query, int k, int32_t* indices,
                        float* squaredDistances) const {
  if (k <= 0 || size() == 0) return 0;
  nanoflann::KNNResultSet<float, int32_t> result(static_cast<size_t>(k));
  result.init(indices, squaredDistances);
  tree_->kd.findNeighbors(result, query, nanoflann::SearchParams());
  return static_cast<int>(result.size());
}

}  // namespace tvm
