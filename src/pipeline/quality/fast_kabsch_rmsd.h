#pragma once
// The RMS residual of the best rigid fit between two small point sets without forming the
// rotation: by Horn's quaternion form the best fit's Σ q·R p is the largest eigenvalue of a
// 4 × 4 matrix built from the cross-covariance, found as the largest root of its
// characteristic polynomial by Newton's method from an upper bound (Theobald's QCP, 2005).
// About 20× cheaper than an SVD per neighbourhood, which is what makes the Kabsch RMSD of
// 4000 neighbourhoods × 250 frames a fraction of a second.
#include <span>

#include "pipeline/model/geometry.h"

namespace tvm {

// sqrt(min over rotations R and translations t of mean_j ‖R from_j + t − to_j‖²) over the
// listed rows; equal (to rounding) to fitting with kabsch() and measuring. 0 for no rows.
double fastKabschRmsd(const Points& from, const Points& to, std::span<const int> rows);

}  // namespace tvm
