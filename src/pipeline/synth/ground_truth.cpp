#include "pipeline/synth/ground_truth.h"

#include <tbb/parallel_for.h>

#include <cassert>

namespace tvm::synth {

GroundTruth::GroundTruth(std::shared_ptr<const Humanoid> body, std::vector<Pose> poses)
    : body_(std::move(body)) {
  posed_.reserve(poses.size() + 1);
  posed_.emplace_back(*body_, body_->skeleton().restPose());
  for (const Pose& pose : poses)
    posed_.emplace_back(*body_, pose);
}

const PosedHumanoid& GroundTruth::posed(int frame) const {
  assert(frame >= kRestFrame && frame < frameCount());
  return posed_[frame + 1];
}

namespace {

Eigen::Vector3f mapWith(const GroundTruth& truth, int a, int b, const Eigen::Vector3f& p,
                        std::vector<float>& weights) {
  if (a == b) return p;
  const PosedHumanoid& from = truth.posed(a);
  from.boneWeights(p, weights);
  const Pose& poseA = from.pose();
  const Pose& poseB = truth.pose(b);
  Eigen::Vector3f q = Eigen::Vector3f::Zero();
  for (size_t bone = 0; bone < weights.size(); ++bone) {
    if (weights[bone] == 0.f) continue;
    // T_b ∘ T_a⁻¹ applied to p, bone by bone in a fixed order.
    const Eigen::Vector3f rest = poseA[bone].rotation.transpose() * (p - poseA[bone].translation);
    q += weights[bone] * (poseB[bone].rotation * rest + poseB[bone].translation);
  }
  return q;
}

}  // namespace

Eigen::Vector3f mapPoint(const GroundTruth& truth, int frameA, int frameB,
                         const Eigen::Vector3f& p) {
  std::vector<float> weights;
  return mapWith(truth, frameA, frameB, p, weights);
}

Points mapPoints(const GroundTruth& truth, int frameA, int frameB,
                 const Eigen::Ref<const Points>& points) {
  Points out(points.rows(), 3);
  tbb::parallel_for(
      tbb::blocked_range<Eigen::Index>(0, points.rows(), 256),
      [&](const tbb::blocked_range<Eigen::Index>& range) {
        std::vector<float> weights;
        for (Eigen::Index i = range.begin(); i != range.end(); ++i)
          out.row(i) =
              mapWith(truth, frameA, frameB, points.row(i).transpose(), weights).transpose();
      });
  return out;
}

}  // namespace tvm::synth
