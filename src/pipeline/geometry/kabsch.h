#pragma once
// The Kabsch fit: the rigid motion (no scaling) that best maps one point set onto another in
// the least-squares sense, optionally weighted. Carries edits from frame to frame, moves
// tracked neighbourhoods and measures how rigidly they move.
#include <Eigen/Core>
#include <span>

#include "pipeline/model/geometry.h"

namespace tvm {

// Rotation R minimising Σ w ‖R p − q‖² for centred point sets, given the weighted
// cross-covariance H = Σ w p qᵀ. Never a reflection: when the best orthogonal map would be
// one, the axis of the smallest singular value is flipped (d = sign det(V Uᵀ)).
Eigen::Matrix3d kabschRotation(const Eigen::Matrix3d& covariance);

// Rigid motion T minimising Σ_i w_i ‖T(from_i) − to_i‖² over the rows listed in `rows`
// (all rows when empty). `weights` is empty (all 1) or has one entry per listed row; the
// centroids are weighted by w / Σ w, once. Accumulates in double. `from` and `to` are
// #P × 3 with the same row count. With fewer than 3 usable points the rotation is the
// best one the data determines (identity when all points coincide).
RigidTransform kabsch(const Points& from, const Points& to, std::span<const int> rows = {},
                      std::span<const float> weights = {});

}  // namespace tvm
