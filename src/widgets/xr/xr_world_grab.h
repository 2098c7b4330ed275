#pragma once
// Where the scene stands while the squeeze holds it (Qt-free): one hand carries it rigidly
// with the grip; two hands scale it by how far apart they move, turn it about the vertical
// by how the line between them turns (the floor stays level) and carry it with their
// midpoint. Both from the placement and the hands at the moment the hold began.
#include "widgets/xr/xr_view_math.h"

namespace tvm {

// placement' = D ∘ placement, D = gripNow ∘ gripAtGrab⁻¹.
Similarity oneHandPlacement(const Similarity& atGrab, const RigidPose& gripAtGrab,
                            const RigidPose& gripNow);

// placement' = D ∘ placement, D(x) = m' + k · R_y(θ) (x − m): m, m' the midpoints, k the
// ratio of the hands' distances, θ the turn of their horizontal line. A hand pair closer
// than a millimetre at the grab keeps the scale.
Similarity twoHandPlacement(const Similarity& atGrab, const Eigen::Vector3d& leftAtGrab,
                            const Eigen::Vector3d& rightAtGrab, const Eigen::Vector3d& leftNow,
                            const Eigen::Vector3d& rightNow);

}  // namespace tvm
