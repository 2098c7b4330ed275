#pragma once
// The sample humanoid's skeleton: bones with a rest joint, forward kinematics from local
// joint rotations to one world rigid transform per bone (rest space → posed space).
// y is up, the figure faces +z, its left is +x, and it stands on y = 0.
#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "pipeline/model/geometry.h"

namespace tvm::synth {

struct Bone {
  std::string name;
  int parent = -1;        // index into Skeleton::bones(), -1 for the root
  Eigen::Vector3f joint;  // rest position of the joint the bone rotates about
  Eigen::Vector3f tail;   // rest position of the bone's far end
  float length() const { return (tail - joint).norm(); }
};

// World transforms of every bone, indexed like Skeleton::bones(): p_posed = T_b(p_rest).
using Pose = std::vector<RigidTransform>;

class Skeleton {
 public:
  // The 16-bone humanoid (pelvis root, spine, neck, head, arms, hands, legs, feet).
  static Skeleton humanoid();
  explicit Skeleton(std::vector<Bone> bones);

  const std::vector<Bone>& bones() const { return bones_; }
  int boneCount() const { return static_cast<int>(bones_.size()); }
  const Bone& bone(int index) const { return bones_[index]; }
  // Index of the bone called `name`, or -1.
  int find(std::string_view name) const;
  // Throws Error when there is no bone called `name`.
  int require(std::string_view name) const;
  const std::vector<int>& children(int bone) const { return children_[bone]; }

  // Every bone at rest: identity transforms.
  Pose restPose() const;

  // World transforms from local rotations about each bone's rest joint (given in rest-space
  // axes), composed from the root down, then moved by `rootTranslation`:
  // T_b = T_parent ∘ (rotate local[b] about joint_b), T_root = translate ∘ rotate.
  // Computed in double so the result does not depend on evaluation order.
  Pose forwardKinematics(const std::vector<Eigen::Matrix3d>& local,
                         const Eigen::Vector3d& rootTranslation) const;

 private:
  std::vector<Bone> bones_;  // parents before children
  std::vector<std::vector<int>> children_;
};

// Applies a rigid transform to a point.
inline Eigen::Vector3f apply(const RigidTransform& t, const Eigen::Vector3f& p) {
  return t.rotation * p + t.translation;
}
// The transform mapping frame-a posed space to frame-b posed space for one bone: T_b ∘ T_a⁻¹.
RigidTransform relative(const RigidTransform& from, const RigidTransform& to);

}  // namespace tvm::synth
