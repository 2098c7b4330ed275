#pragma once
// The rotation of a center that a stroke only translated, estimated from how its
// neighbourhood moved: the weighted Kabsch fit of its nearest (original) centers from their
// positions before the stroke to after it. With dual-quaternion blending, a bent region then
// turns its surface with it instead of shearing it (issue 3, item 5b: rotation "estimated
// from the center's neighbourhood").
#include <Eigen/Geometry>
#include <span>
#include <vector>

#include "pipeline/edit/center_grid.h"
#include "pipeline/model/geometry.h"

namespace tvm {

// One rotation per listed center, fitting `before` to `before + shift` (shift: what the
// stroke moved each center by, zero for the ones it did not move). Neighbours: the center and its
// `neighbors` nearest in `original` (found in `grid`, a grid over `original`), weighted
// exp(−(d/d_far)²) by their original distance d (the center itself weighs 1, the farthest e^-1).
// When every neighbour has exactly the center's own shift (a pure translation) the rotation is
// exactly the identity, so rigid shifts stay exact.
std::vector<Eigen::Quaternionf> neighbourhoodRotations(const Points& original,
                                                       const CenterGrid& grid, const Points& before,
                                                       const Points& shift,
                                                       std::span<const int32_t> centers,
                                                       int neighbors = 8);

}  // namespace tvm
