#pragma once
// Tracking error against a known motion (the generated humanoid's skeleton, issue #5 step 5):
// how far the centers drift from where the ground truth carries frame 0's centers, and how
// far each center's tracked rigid motion is from the true motion over its cell's voxels.
#include <Eigen/Core>
#include <vector>

#include "pipeline/model/geometry.h"
#include "pipeline/synth/ground_truth.h"
#include "pipeline/track/voxel_cells.h"

namespace tvm {

// x ↦ linear · x + offset.
struct AffineMap {
  Eigen::Matrix3d linear = Eigen::Matrix3d::Identity();
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
};
AffineMap toAffine(const RigidTransform& t);

// Mean over the cell's voxels x of ‖A(x) − B(x)‖², from the cell's moments: with
// M = A.linear − B.linear, d = A.offset − B.offset, m = E[x], S = E[x xᵀ] it is
// tr(M S Mᵀ) + 2 dᵀ M m + ‖d‖², so the cost does not depend on the voxel count.
double meanMapErrorSquared(const AffineMap& a, const AffineMap& b, const CellMoments& cell);

// The ground truth's motion from frame a to frame b near p, as one affine map: the skinning
// blend Σ_b w_b (T_b^{to} ∘ (T_b^{from})⁻¹) with the bone weights held at p's. It maps p
// exactly as mapPoint does, and is exact wherever the weights equal p's (a limb away from a
// joint: a single bone's rigid motion).
AffineMap groundTruthMotion(const synth::GroundTruth& truth, int frameA, int frameB,
                            const Eigen::Vector3f& p);

// error[f][i] = ‖c_i^f − mapPoint(truth, 0, f, c_i^0)‖²: frame 0's centers carried by the
// true motion against the tracked ones. Throws Error when the truth has fewer frames.
std::vector<std::vector<double>> groundTruthSquaredErrors(const std::vector<Points>& frames,
                                                          const synth::GroundTruth& truth);

}  // namespace tvm
