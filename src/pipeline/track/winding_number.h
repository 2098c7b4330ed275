#pragma once
// The generalized winding number w(q) = (1/4π) Σ_t Ω_t(q) of a triangle mesh: 1 inside a
// closed outward-oriented surface, 0 outside, and a smooth in-between value near holes, so
// `w > ½` is a robust inside test for meshes with boundaries or several components.
#include <Eigen/Core>

#include "pipeline/model/geometry.h"

namespace tvm {

// Signed solid angle of triangle (a, b, c) seen from q (Van Oosterom & Strackee), positive
// when q sees the triangle's back (the side opposite to (b − a) × (c − a)).
double solidAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                  const Eigen::Vector3d& q);

// Exact sum over every triangle: O(#F) per query.
double windingNumber(const Mesh& mesh, const Eigen::Vector3d& q);

}  // namespace tvm
