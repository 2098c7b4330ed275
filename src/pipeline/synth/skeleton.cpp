#include "pipeline/synth/skeleton.h"

#include <Eigen/Geometry>
#include <cassert>

#include "pipeline/model/error.h"

namespace tvm::synth {

Skeleton Skeleton::humanoid() {
  // Proportions of a 1.75 tall adult in a relaxed A-pose; arms hang clear of the torso so
  // the hands only meet the body when a clip brings them there.
  std::vector<Bone> b;
  auto add = [&](std::string name, int parent, Eigen::Vector3f joint, Eigen::Vector3f tail) {
    b.push_back(Bone{std::move(name), parent, joint, tail});
    return static_cast<int>(b.size()) - 1;
  };
  const int pelvis = add("pelvis", -1, {0.f, 0.95f, 0.f}, {0.f, 1.05f, 0.f});
  const int spine = add("spine", pelvis, {0.f, 1.05f, 0.f}, {0.f, 1.40f, 0.f});
  const int neck = add("neck", spine, {0.f, 1.40f, 0.f}, {0.f, 1.52f, 0.f});
  add("head", neck, {0.f, 1.52f, 0.f}, {0.f, 1.75f, 0.f});
  for (int side = 0; side < 2; ++side) {
    const float s = side == 0 ? 1.f : -1.f;  // left is +x
    const std::string suffix = side == 0 ? "_l" : "_r";
    const int upper =
        add("upperarm" + suffix, spine, {s * 0.19f, 1.38f, 0.f}, {s * 0.25f, 1.10f, 0.f});
    const int fore =
        add("forearm" + suffix, upper, {s * 0.25f, 1.10f, 0.f}, {s * 0.29f, 0.85f, 0.02f});
    add("hand" + suffix, fore, {s * 0.29f, 0.85f, 0.02f}, {s * 0.31f, 0.68f, 0.03f});
  }
  for (int side = 0; side < 2; ++side) {
    const float s = side == 0 ? 1.f : -1.f;
    const std::string suffix = side == 0 ? "_l" : "_r";
    const int thigh =
        add("thigh" + suffix, pelvis, {s * 0.095f, 0.93f, 0.f}, {s * 0.10f, 0.50f, 0.f});
    const int shin =
        add("shin" + suffix, thigh, {s * 0.10f, 0.50f, 0.f}, {s * 0.10f, 0.08f, -0.01f});
    add("foot" + suffix, shin, {s * 0.10f, 0.08f, -0.01f}, {s * 0.10f, 0.02f, 0.17f});
  }
  return Skeleton(std::move(b));
}

Skeleton::Skeleton(std::vector<Bone> bones) : bones_(std::move(bones)), children_(bones_.size()) {
  for (size_t i = 0; i < bones_.size(); ++i) {
    const int parent = bones_[i].parent;
    if (parent >= static_cast<int>(i) || (parent < 0 && i != 0))
      throw Error("skeleton: bone '" + bones_[i].name +
                  "' must come after its parent (one root, first)");
    if (parent >= 0) children_[parent].push_back(static_cast<int>(i));
  }
}

int Skeleton::find(std::string_view name) const {
  for (size_t i = 0; i < bones_.size(); ++i)
    if (bones_[i].name == name) return static_cast<int>(i);
  return -1;
}

int Skeleton::require(std::string_view name) const {
  const int index = find(name);
  if (index < 0) throw Error("skeleton: no bone called '" + std::string(name) + "'");
  return index;
}

Pose Skeleton::restPose() const {
  return Pose(bones_.size());
}

Pose Skeleton::forwardKinematics(const std::vector<Eigen::Matrix3d>& local,
                                 const Eigen::Vector3d& rootTranslation) const {
  assert(local.size() == bones_.size());
  std::vector<Eigen::Isometry3d> world(bones_.size());
  for (size_t i = 0; i < bones_.size(); ++i) {
    const Eigen::Vector3d joint = bones_[i].joint.cast<double>();
    Eigen::Isometry3d l = Eigen::Isometry3d::Identity();
    l.linear() = local[i];
    l.translation() = joint - local[i] * joint;  // rotation about the rest joint
    world[i] = bones_[i].parent < 0 ? Eigen::Translation3d(rootTranslation) * l
                                    : world[bones_[i].parent] * l;
  }
  Pose pose(bones_.size());
  for (size_t i = 0; i < bones_.size(); ++i) {
    pose[i].rotation = world[i].linear().cast<float>();
    pose[i].translation = world[i].translation().cast<float>();
  }
  return pose;
}

RigidTransform relative(const RigidTransform& from, const RigidTransform& to) {
  RigidTransform r;
  r.rotation = to.rotation * from.rotation.transpose();
  r.translation = to.translation - r.rotation * from.translation;
  return r;
}

}  // namespace tvm::synth
