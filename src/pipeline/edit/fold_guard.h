#pragma once
// No folded surfaces. An edit moves center j by w(c_j) · t (a translation t, weights from the
// brush), a map whose Jacobian is I + t ∇wᵀ: it folds space — and the surface in it — where
// t · ∇w < −1, ahead of a drag longer than about half the radius (a Gaussian's weight falls
// by at most 1.84/r per unit length). Applied instead as n steps of t/n, each re-spread from
// where the effector has got to, every step's map has a Jacobian determinant ≥ 1/2 when
// n ≥ 2 |t| max|∇w|; a composition of maps that keep orientation keeps it, so no triangle
// turns over, and the effector still moves by the whole t. This file plans those steps and
// counts folded triangles (for tests and the bench).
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

// Triangles non-degenerate in `before` whose normal turns by more than `degrees` in `after`
// (brute force, in double; the same vertex count and triangles in both).
int countTurnedTriangles(const Points& before, const Points& after, const Triangles& triangles,
                         double degrees = 90.0);

}  // namespace tvm
