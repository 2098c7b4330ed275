#pragma once
// Anderson acceleration (type II) of a fixed-point iteration x ← G(x): from the last few
// iterates and their images, the next iterate is the combination of the images whose
// residuals G(x) − x cancel best in the least-squares sense (Walker & Ni 2011; Peng et al.
// 2018 use it for Lloyd and local-global ARAP solvers, which is what tracking iterates).
// The caller safeguards: a mixed iterate whose residual grows is discarded with reset().
#include <Eigen/Core>
#include <deque>

namespace tvm {

class AndersonMixer {
 public:
  // `depth`: how many earlier residual differences are kept (0: plain iteration).
  explicit AndersonMixer(int depth) : depth_(depth) {}

  // The next iterate from x and g = G(x) (both n-vectors; n fixed between resets).
  Eigen::VectorXd mix(const Eigen::VectorXd& x, const Eigen::VectorXd& g);
  // Forgets the history: the next mix() returns g.
  void reset();
  int history() const { return static_cast<int>(residualSteps_.size()); }

 private:
  int depth_;
  Eigen::VectorXd lastResidual_, lastImage_;
  std::deque<Eigen::VectorXd> residualSteps_, imageSteps_;  // Δf, Δg, oldest first
};

}  // namespace tvm
