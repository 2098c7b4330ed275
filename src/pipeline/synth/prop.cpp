#include "pipeline/synth/prop.h"

#include <cassert>

#include "pipeline/synth/skeleton.h"

namespace tvm::synth {

RigidTransform Prop::pose(int frame) const {
  assert(frame >= -1 && frame < frameCount());
  return frame < 0 ? RigidTransform{} : poses[frame];
}

Eigen::Vector3f Prop::center(int frame) const {
  return apply(pose(frame), restCenter);
}

float Prop::signedDistance(int frame, const Eigen::Vector3f& p) const {
  return (p - center(frame)).norm() - radius;
}

}  // namespace tvm::synth
