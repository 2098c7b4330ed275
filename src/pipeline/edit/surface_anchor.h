#pragma once
// A stroke anchored at a surface point (the grab tools: the point under the cursor follows
// the cursor). The point is bound to the centers around it as a vertex is (surface_binding.h),
// so under the blending it moves by Σ w̄_i · (what center i moves), w̄ its binding weights. With
// brush weights b_i < 1 that is less than the edit; so every weight is raised to
// min(1, g · b) with the gain g that makes Σ w̄_i min(1, g b_i) = 1: the point moves with the
// whole edit. When locks or paint keep its centers from reaching that, g stops where they
// all are saturated and `follow` says how much of the edit the point gets.
#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "pipeline/edit/surface_binding.h"

namespace tvm {

struct AnchorBinding {
  std::vector<int32_t> centers;
  std::vector<float> weights;  // sum to 1
};

// The point's binding to `centers` (their current positions) with the session's settings.
AnchorBinding bindAnchor(const Points& centers, const Eigen::Vector3f& point,
                         const BindingSettings& settings);

struct AnchorGain {
  float gain = 1;
  float follow = 1;  // Σ w̄_i min(1, g b_i): 1 unless the point's centers cannot get there
};

// The gain for brush weights `weights` (one per center). Exact: the piecewise linear
// equation is solved segment by segment, in double.
AnchorGain anchorGain(const AnchorBinding& binding, std::span<const float> weights);

}  // namespace tvm
