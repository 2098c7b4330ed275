#include "pipeline/edit/neighbourhood_rotation.h"

#include <cmath>

#include "pipeline/geometry/kabsch.h"

namespace tvm {

std::vector<Eigen::Quaternionf> neighbourhoodRotations(const Points& original,
                                                       const CenterGrid& grid, const Points& before,
                                                       const Points& shift,
                                                       std::span<const int32_t> centers,
                                                       int neighbors) {
  std::vector<Eigen::Quaternionf> rotations(centers.size(), Eigen::Quaternionf::Identity());
  const int k = std::max(1, neighbors) + 1;  // the center itself comes first
  std::vector<int32_t> ids(k);
  std::vector<int> rows(k);
  std::vector<float> d2(k), weights(k);
  Points after;  // before + shift, formed when the first non-rigid neighbourhood needs it
  for (size_t i = 0; i < centers.size(); ++i) {
    const int32_t c = centers[i];
    const int n = grid.nearest(original.row(c).data(), k, ids.data(), d2.data());
    bool rigidShift = true;
    for (int j = 0; j < n && rigidShift; ++j)
      rigidShift = (shift.row(ids[j]).array() == shift.row(c).array()).all();
    if (rigidShift || n < 3) continue;
    const float far = std::max(d2[n - 1], 1e-30f);
    for (int j = 0; j < n; ++j) {
      rows[j] = ids[j];
      weights[j] = std::exp(-d2[j] / far);
    }
    if (after.rows() == 0) after = before + shift;
    const RigidTransform t = kabsch(before, after, std::span<const int>(rows.data(), n),
                                    std::span<const float>(weights.data(), n));
    rotations[i] = Eigen::Quaternionf(t.rotation).normalized();
  }
  return rotations;
}

}  // namespace tvm
