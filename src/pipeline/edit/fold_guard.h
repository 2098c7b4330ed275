#pragma once
// No folded surfaces. An edit moves center j by w(c_j) · t (a translation t, weights from the
// brush), a map whose Jacobian is I + t ∇wᵀ: it folds space — and the surface in it — where
// t · ∇w < −1, ahead of a drag longer than about half the radius (a Gaussian's weight falls
// by at most 1.84/r per unit length). Applied instead as n steps of t/n, each re-spread from
// where the effector has got to, every step's map has a Jacobian determinant ≥ 1/2 when
// n ≥ 2 |t| max|∇w|; a composition of maps that keep orientation keeps it, and the effector
// still moves by the whole t. The surface follows the centers through its binding, whose
// weights can be steeper than the brush, so the session also checks the frame's surface
// after the flow and, where a triangle would still turn over, keeps the largest share of
// the motion that turns none (the rule wins over the drag, and the report says so). This
// file plans the steps and counts folded triangles.
#include <vector>

#include "pipeline/edit/brush.h"
#include "pipeline/model/geometry.h"

namespace tvm {

// The steepest fall of the brush's weight per unit length: the falloff's, times the
// strength and the anisotropy's largest stretch. +∞ for the hard falloff (a step), 0 for the
// constant one.
double brushSlope(const Brush& brush);

inline constexpr int kMaxFlowSteps = 64;

struct FlowPlan {
  int steps = 1;
  bool wouldFold = false;  // in one step the motion would fold space within the brush
};

// For a motion moving a center by at most `displacement` with weights falling by at most
// `slope` per unit length: steps = ⌈2 · displacement · slope⌉ in [1, kMaxFlowSteps].
FlowPlan planFlow(double displacement, double slope);

// Shape quality of a triangle: 4√3 · area / Σ edge², 1 for an equilateral one, 0 for a
// degenerate one (an iso-surface's slivers, with an angle near 180°, score below 0.2).
double triangleQuality(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                       const Eigen::Vector3d& c);

// Triangles of quality ≥ `minQuality` (> 0: non-degenerate) in `before` whose normal turns
// by more than `degrees` in `after` (brute force, in double; the same vertex count and
// triangles in both).
int countTurnedTriangles(const Points& before, const Points& after, const Triangles& triangles,
                         double degrees = 90.0, double minQuality = 0.0);

// The quality below which a triangle counts as degenerate for the no-fold rule.
inline constexpr double kDegenerateQuality = 0.2;

// Whether a triangle with a vertex flagged in `moved` (one flag per vertex) and of quality
// ≥ kDegenerateQuality in `before` turns by more than 90° in `after`.
bool anyTurned(const Points& before, const Points& after, const Triangles& triangles,
               const std::vector<char>& moved);

}  // namespace tvm
