#pragma once
// Ground truth of a generated sample: the body and its pose in every frame, and the mapping
// of a point from one frame to another through the skeleton. A point is carried by the
// bones near it in frame a (weights from PosedHumanoid::boneWeights), each bone moving it
// rigidly by T_b ∘ T_a⁻¹, and the results blended linearly. Where one bone has all the
// weight (limbs away from joints) the map is exactly that bone's rigid motion.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "pipeline/model/geometry.h"
#include "pipeline/synth/humanoid.h"

namespace tvm::synth {

// Frame index of the rest pose (the figure standing with arms hanging), accepted wherever a
// frame index is.
inline constexpr int kRestFrame = -1;

class GroundTruth {
 public:
  GroundTruth(std::shared_ptr<const Humanoid> body, std::vector<Pose> poses);

  const Humanoid& body() const { return *body_; }
  int frameCount() const { return static_cast<int>(posed_.size()) - 1; }
  // The pose of `frame` (or the rest pose for kRestFrame).
  const Pose& pose(int frame) const { return posed(frame).pose(); }
  const PosedHumanoid& posed(int frame) const;

 private:
  std::shared_ptr<const Humanoid> body_;
  std::vector<PosedHumanoid> posed_;  // rest first, then frame 0, 1, ...
};

// Maps p (posed space of frame a) to frame b. mapPoint(gt, a, a, p) == p exactly.
Eigen::Vector3f mapPoint(const GroundTruth& truth, int frameA, int frameB,
                         const Eigen::Vector3f& p);
// mapPoint for every row of `points` (#P × 3), in parallel; the result does not depend on
// the thread count.
Points mapPoints(const GroundTruth& truth, int frameA, int frameB,
                 const Eigen::Ref<const Points>& points);

}  // namespace tvm::synth
