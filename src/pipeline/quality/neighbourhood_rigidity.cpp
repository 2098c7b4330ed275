#include "pipeline/quality/neighbourhood_rigidity.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "pipeline/geometry/kabsch.h"
#include "pipeline/geometry/point_index.h"

namespace tvm {

std::vector<std::vector<int>> nearestNeighbourhoods(const Points& first, int k) {
  const int K = static_cast<int>(first.rows());
  std::vector<std::vector<int>> out(static_cast<size_t>(K));
  if (K == 0) return out;
  const PointIndex index(first);
  const int n = std::clamp(k, 1, K);
  tbb::parallel_for(0, K, [&](int i) {
    std::vector<int32_t> ids(static_cast<size_t>(n));
    std::vector<float> d2(static_cast<size_t>(n));
    const int found = index.nearest(first.row(i).data(), n, ids.data(), d2.data());
    out[i].assign(ids.begin(), ids.begin() + found);
    // Coincident centers may come back in any order: put i first.
    const auto self = std::find(out[i].begin(), out[i].end(), i);
    if (self == out[i].end()) out[i].back() = i;
    std::iter_swap(out[i].begin(), std::find(out[i].begin(), out[i].end(), i));
  });
  return out;
}

std::vector<double> kabschRmsd(const Points& from, const Points& to,
                               const std::vector<std::vector<int>>& neighbourhoods) {
  std::vector<double> out(neighbourhoods.size(), 0.0);
  tbb::parallel_for(size_t{0}, neighbourhoods.size(), [&](size_t i) {
    const std::vector<int>& rows = neighbourhoods[i];
    if (rows.empty()) return;
    const RigidTransform fit = kabsch(from, to, rows);
    const Eigen::Matrix3d R = fit.rotation.cast<double>();
    const Eigen::Vector3d t = fit.translation.cast<double>();
    double sum = 0;
    for (int j : rows)
      sum += (R * from.row(j).cast<double>().transpose() + t - to.row(j).cast<double>().transpose())
                 .squaredNorm();
    out[i] = std::sqrt(sum / static_cast<double>(rows.size()));
  });
  return out;
}

}  // namespace tvm
