#include "pipeline/synth/ground_truth.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cassert>
#include <string>

#include "pipeline/model/error.h"

namespace tvm::synth {

GroundTruth::GroundTruth(std::shared_ptr<const Humanoid> body, std::vector<Pose> poses,
                         std::optional<Prop> prop)
    : body_(std::move(body)), prop_(std::move(prop)) {
  if (prop_ && prop_->frameCount() != static_cast<int>(poses.size()))
    throw Error("synth: the prop has " + std::to_string(prop_->frameCount()) +
                " frames, the body " + std::to_string(poses.size()));
  posed_.reserve(poses.size() + 1);
  posed_.emplace_back(*body_, body_->skeleton().restPose());
  for (const Pose& pose : poses)
    posed_.emplace_back(*body_, pose);
}

float GroundTruth::signedDistance(int frame, const Eigen::Vector3f& p) const {
  const float body = posed(frame).signedDistance(p);
  return prop_ ? std::min(body, prop_->signedDistance(frame, p)) : body;
}

void GroundTruth::bounds(int frame, Eigen::Vector3f& lo, Eigen::Vector3f& hi) const {
  posed(frame).bounds(lo, hi);
  if (!prop_) return;
  const Eigen::Vector3f r = Eigen::Vector3f::Constant(prop_->radius);
  lo = lo.cwiseMin(prop_->center(frame) - r);
  hi = hi.cwiseMax(prop_->center(frame) + r);
}

bool GroundTruth::onProp(int frame, const Eigen::Vector3f& p) const {
  return prop_ && prop_->signedDistance(frame, p) < posed(frame).signedDistance(p);
}

const PosedHumanoid& GroundTruth::posed(int frame) const {
  assert(frame >= kRestFrame && frame < frameCount());
  return posed_[frame + 1];
}

namespace {

Eigen::Vector3f mapWith(const GroundTruth& truth, int a, int b, const Eigen::Vector3f& p,
                        std::vector<float>& weights) {
  if (a == b) return p;
  if (truth.onProp(a, p)) {
    const Prop& prop = *truth.prop();
    return apply(relative(prop.pose(a), prop.pose(b)), p);
  }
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
