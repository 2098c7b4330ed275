#pragma once
// Which center of one sampling is which of another's: two independent trackings of the same
// volume (two segments of a long capture) sample it with the same K but in their own order,
// so segment k + 1's centers are matched to segment k's over the frames both tracked, by the
// assignment of least total squared distance (Hungarian method, dlib's max_cost_assignment).
#include <vector>

#include "pipeline/model/geometry.h"

namespace tvm {

// cost(i, j) = Σ_f ‖a_f(i) − b_f(j)‖² over the frames given (each a_f, b_f K × 3, same K).
Eigen::MatrixXd matchingCosts(const std::vector<Points>& a, const std::vector<Points>& b);

// The assignment minimising Σ_i cost(i, match[i]): match[i] is the row of b that becomes
// center i. Costs are rounded to integers of cost.maxCoeff() / 2³⁰ (the solver is exact in
// integers), so assignments that differ by less than that may tie. Throws Error on no frames
// or center counts that differ.
std::vector<int> matchCenters(const std::vector<Points>& a, const std::vector<Points>& b);
std::vector<int> optimalAssignment(const Eigen::MatrixXd& cost);

// The total cost of an assignment.
double assignmentCost(const Eigen::MatrixXd& cost, const std::vector<int>& match);

}  // namespace tvm
