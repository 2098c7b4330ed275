#include "pipeline/segments/center_matching.h"

#include <dlib/optimization/max_cost_assignment.h>

#include <cmath>
#include <string>

#include "pipeline/model/error.h"

namespace tvm {

Eigen::MatrixXd matchingCosts(const std::vector<Points>& a, const std::vector<Points>& b) {
  if (a.empty() || a.size() != b.size())
    throw Error("stitch: matching needs the same frames of both segments (" +
                std::to_string(a.size()) + " against " + std::to_string(b.size()) + ")");
  const Eigen::Index K = a.front().rows();
  Eigen::MatrixXd cost = Eigen::MatrixXd::Zero(K, K);
  for (size_t f = 0; f < a.size(); ++f) {
    if (a[f].rows() != K || b[f].rows() != K)
      throw Error("stitch: the segments have different center counts (" +
                  std::to_string(a[f].rows()) + " against " + std::to_string(b[f].rows()) + ")");
    const Eigen::MatrixXd A = a[f].cast<double>(), B = b[f].cast<double>();
    // ‖a − b‖² = ‖a‖² + ‖b‖² − 2 a·b, for all pairs at once.
    cost += A.rowwise().squaredNorm().replicate(1, K) +
            B.rowwise().squaredNorm().transpose().replicate(K, 1) - 2.0 * A * B.transpose();
  }
  return cost.cwiseMax(0.0);
}

std::vector<int> optimalAssignment(const Eigen::MatrixXd& cost) {
  const long K = static_cast<long>(cost.rows());
  if (K == 0 || cost.cols() != K) throw Error("stitch: the cost matrix must be square");
  const double largest = cost.maxCoeff();
  const double unit = largest > 0 ? largest / double(1 << 30) : 1.0;
  // dlib maximises; the largest cost becomes 0 and the cheapest pairing the largest value.
  dlib::matrix<long> value(K, K);
  for (long i = 0; i < K; ++i)
    for (long j = 0; j < K; ++j)
      value(i, j) = static_cast<long>(std::llround((largest - cost(i, j)) / unit));
  const std::vector<long> assignment = dlib::max_cost_assignment(value);
  return std::vector<int>(assignment.begin(), assignment.end());
}

std::vector<int> matchCenters(const std::vector<Points>& a, const std::vector<Points>& b) {
  return optimalAssignment(matchingCosts(a, b));
}

double assignmentCost(const Eigen::MatrixXd& cost, const std::vector<int>& match) {
  double total = 0;
  for (size_t i = 0; i < match.size(); ++i)
    total += cost(static_cast<Eigen::Index>(i), match[i]);
  return total;
}

}  // namespace tvm
