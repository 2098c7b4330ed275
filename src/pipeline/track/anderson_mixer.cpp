#include "pipeline/track/anderson_mixer.h"

#include <Eigen/QR>

namespace tvm {

void AndersonMixer::reset() {
  lastResidual_.resize(0);
  lastImage_.resize(0);
  residualSteps_.clear();
  imageSteps_.clear();
}

Eigen::VectorXd AndersonMixer::mix(const Eigen::VectorXd& x, const Eigen::VectorXd& g) {
  const Eigen::VectorXd f = g - x;
  if (depth_ <= 0) return g;
  if (lastResidual_.size() == f.size()) {
    residualSteps_.push_back(f - lastResidual_);
    imageSteps_.push_back(g - lastImage_);
    if (static_cast<int>(residualSteps_.size()) > depth_) {
      residualSteps_.pop_front();
      imageSteps_.pop_front();
    }
  }
  lastResidual_ = f;
  lastImage_ = g;
  const int m = history();
  if (m == 0) return g;
  Eigen::MatrixXd dF(f.size(), m), dG(f.size(), m);
  for (int j = 0; j < m; ++j) {
    dF.col(j) = residualSteps_[j];
    dG.col(j) = imageSteps_[j];
  }
  // γ = argmin ‖f − ΔF γ‖; rank-revealing, so nearly dependent steps are dropped.
  const Eigen::VectorXd gamma = dF.colPivHouseholderQr().solve(f);
  if (!gamma.allFinite()) return g;
  return g - dG * gamma;
}

}  // namespace tvm
