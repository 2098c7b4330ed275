#pragma once
// Ground truth of a generated sample: the body and its pose in every frame, and the mapping
// of a point from one frame to another through the skeleton. A point is carried by the
// bones near it in frame a (weights from PosedHumanoid::boneWeights), each bone moving it
// rigidly by T_b ∘ T_a⁻¹, and the results blended linearly. Where one bone has all the
// weight (limbs away from joints) the map is exactly that bone's rigid motion. A sample may
// also hold a prop (a ball, see Prop): a point nearer the prop's surface than the body's (by
// signed distance) belongs to the prop and moves with its rigid transform.
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

#include "pipeline/model/geometry.h"
#include "pipeline/synth/humanoid.h"
#include "pipeline/synth/prop.h"

namespace tvm::synth {

// Frame index of the rest pose (the figure standing with arms hanging), accepted wherever a
// frame index is.
inline constexpr int kRestFrame = -1;

class GroundTruth {
 public:
  // Throws Error when the prop has another frame count than `poses`.
  GroundTruth(std::shared_ptr<const Humanoid> body, std::vector<Pose> poses,
              std::optional<Prop> prop = std::nullopt);

  const Humanoid& body() const { return *body_; }
  int frameCount() const { return static_cast<int>(posed_.size()) - 1; }
  // The pose of `frame` (or the rest pose for kRestFrame).
  const Pose& pose(int frame) const { return posed(frame).pose(); }
  const PosedHumanoid& posed(int frame) const;
  // The prop, or nullptr for a body alone.
  const Prop* prop() const { return prop_ ? &*prop_ : nullptr; }

  // The scene of `frame` (body ∪ prop): signed distance, negative inside, and a box
  // containing it.
  float signedDistance(int frame, const Eigen::Vector3f& p) const;
  void bounds(int frame, Eigen::Vector3f& lo, Eigen::Vector3f& hi) const;
  // Whether p (posed space of `frame`) belongs to the prop rather than the body.
  bool onProp(int frame, const Eigen::Vector3f& p) const;

 private:
  std::shared_ptr<const Humanoid> body_;
  std::vector<PosedHumanoid> posed_;  // rest first, then frame 0, 1, ...
  std::optional<Prop> prop_;
};

// Maps p (posed space of frame a) to frame b. mapPoint(gt, a, a, p) == p exactly.
Eigen::Vector3f mapPoint(const GroundTruth& truth, int frameA, int frameB,
                         const Eigen::Vector3f& p);
// mapPoint for every row of `points` (#P × 3), in parallel; the result does not depend on
// the thread count.
Points mapPoints(const GroundTruth& truth, int frameA, int frameB,
                 const Eigen::Ref<const Points>& points);

}  // namespace tvm::synth
