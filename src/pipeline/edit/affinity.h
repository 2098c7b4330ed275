#pragma once
// How strongly center j moves with center e over the whole sequence, from the trajectories
// of the original centers (the 2024 reference's distance-direction affinity):
//   a_ej = exp(−(D_ej / (α s))²) · exp(−(O_ej / (β s)²)²)
// D_ej = max over frames of ‖c_e − c_j‖, O_ej = max over frame steps of max(0, −u_e · u_j)
// (u: a center's motion to the next frame; positive when the two move in opposing
// directions), s = the sequence's mean center spacing, so α and β are in spacings and the
// result does not depend on the sequence's units. The exponent is evaluated in double and
// the product is a plain exp, which goes to 0, never NaN.
#include <memory>
#include <mutex>
#include <span>
#include <unordered_map>
#include <vector>

#include "pipeline/model/geometry.h"

namespace tvm {

struct AffinitySettings {
  double distanceScale = 4.0;  // α: a pair always 4 spacings apart has affinity e^-1
  double motionScale = 0.5;    // β
};

class TrajectoryAffinity {
 public:
  // `frames[f]` are frame f's original centers (#K × 3, the same K everywhere). Kept by
  // pointer: they must outlive this object.
  TrajectoryAffinity(std::vector<const Points*> frames, AffinitySettings settings);

  const AffinitySettings& settings() const { return settings_; }
  // Mean over frames of the mean distance from each center to its nearest other center.
  // Computed on first use.
  double spacing() const;
  // a_e· for every center (a_ee = 1); computed on first use and cached.
  std::span<const float> row(int effector) const;
  // Both may be called from any thread at any time, also while another computes.

 private:
  std::unique_ptr<std::vector<float>> computeRow(int effector) const;

  std::vector<const Points*> frames_;
  AffinitySettings settings_;
  mutable std::once_flag spacingOnce_;
  mutable double spacing_ = 0;
  mutable std::mutex mutex_;  // guards rows_ (not their values: a stored row never changes)
  mutable std::unordered_map<int, std::unique_ptr<std::vector<float>>> rows_;
};

}  // namespace tvm
