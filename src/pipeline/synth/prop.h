#pragma once
// A prop: a rigid ball beside the humanoid, a body of its own in the scene (a basketball a
// scanned player dribbles). Its shape is a sphere at `restCenter` in rest space; every frame
// has one rigid transform (rest → posed) and whether the hand holds it then. The scene a
// frame shows is the union of body and prop, so where they touch the surfaces merge.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "pipeline/model/geometry.h"

namespace tvm::synth {

struct Prop {
  float radius = 0.12f;
  // Beside the figure at rest (clear of it), resting on the floor.
  Eigen::Vector3f restCenter = Eigen::Vector3f(-0.65f, 0.12f, 0.f);
  std::vector<RigidTransform> poses;  // per frame, rest → posed
  std::vector<char> held;             // per frame: 1 while the hand holds it
  std::string hand = "hand_r";        // the bone of the hand that holds it

  int frameCount() const { return static_cast<int>(poses.size()); }
  // The transform of `frame`; identity for kRestFrame (−1).
  RigidTransform pose(int frame) const;
  Eigen::Vector3f center(int frame) const;
  // Exact signed distance to the ball in `frame` (negative inside).
  float signedDistance(int frame, const Eigen::Vector3f& p) const;
};

}  // namespace tvm::synth
