#pragma once
// Unit dual quaternions for rigid motions and their blending (Kavan et al., "Geometric
// skinning with approximate dual quaternion blending"). q = r + ε d with dual d = ½ t r;
// p ↦ r p r* + 2 (d r*).xyz.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <span>

#include "pipeline/model/geometry.h"

namespace tvm {

struct DualQuaternion {
  Eigen::Quaternionf real = Eigen::Quaternionf::Identity();
  Eigen::Quaternionf dual{0, 0, 0, 0};

  static DualQuaternion identity() { return {}; }
  static DualQuaternion fromRigid(const Eigen::Quaternionf& rotation,
                                  const Eigen::Vector3f& translation);
  static DualQuaternion fromRigid(const RigidTransform& t);

  Eigen::Vector3f translation() const;
  Eigen::Vector3f apply(const Eigen::Vector3f& p) const;
  RigidTransform toRigid() const;
  // Unit real part and dual orthogonal to it (what a blend needs before it is applied).
  DualQuaternion normalized() const;
};

// Weighted blend Σ w_i q_i, normalised. The sign of each q_i is first aligned with q_0 (q and
// −q are the same motion; without this, a motion stored with w < 0 blends towards a
// 360° turn). Weights need not sum to 1. `weights` and `motions` have equal length ≥ 1.
DualQuaternion blend(std::span<const DualQuaternion> motions, std::span<const float> weights);

}  // namespace tvm
