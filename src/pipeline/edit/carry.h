#pragma once
// Carrying an edit from the frame it was made in to every other frame: one rigid motion A_g
// per frame g, mapping the effector's neighbourhood in the edited frame to frame g (identity
// at the edited frame). The stroke's motion M becomes A_g ∘ M ∘ A_g⁻¹ in frame g, so a
// translation t becomes R_g t and a rotation edit keeps turning about the carried axis.
#include <functional>
#include <span>
#include <vector>

#include "pipeline/edit/operation.h"

namespace tvm {

// Position of `center` in `frame` (the current, edited state).
using CenterPositions = std::function<Eigen::Vector3f(int frame, int center)>;

// The k nearest centers of `effector` in `frame` (the effector first, then by distance,
// ties by index): the published "Kabsch neighbours", found once per stroke.
std::vector<int32_t> nearestNeighbors(const CenterPositions& positions, int frame, int centers,
                                      int effector, int k);

// The k centers with the largest affinity to the effector (the effector first; ties by
// index), skipping zero affinities.
std::vector<int32_t> mostAffineNeighbors(std::span<const float> affinity, int effector, int k);

// A_g for g in [0, frames). ChainedKabsch: unweighted Kabsch of the nearest neighbours from each
// frame to the next, chained outwards from `frame`. Rigid: weighted Kabsch (weights = the
// affinities) of the most affine neighbours directly from `frame` to g, so no error
// accumulates. `affinity` may be empty for ChainedKabsch.
std::vector<RigidTransform> carryTransforms(const CenterPositions& positions, int frames,
                                            int centers, int frame, int effector,
                                            const CarrySettings& settings,
                                            std::span<const float> affinity);

}  // namespace tvm
