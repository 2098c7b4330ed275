#include "pipeline/edit/dual_quaternion.h"

#include <cassert>

namespace tvm {

DualQuaternion DualQuaternion::fromRigid(const Eigen::Quaternionf& rotation,
                                         const Eigen::Vector3f& translation) {
  DualQuaternion q;
  q.real = rotation.normalized();
  const Eigen::Quaternionf t(0, translation.x(), translation.y(), translation.z());
  q.dual.coeffs() = 0.5f * (t * q.real).coeffs();
  return q;
}

DualQuaternion DualQuaternion::fromRigid(const RigidTransform& t) {
  return fromRigid(Eigen::Quaternionf(t.rotation), t.translation);
}

Eigen::Vector3f DualQuaternion::translation() const {
  return 2.0f * (dual * real.conjugate()).vec();
}

Eigen::Vector3f DualQuaternion::apply(const Eigen::Vector3f& p) const {
  return real * p + translation();
}

RigidTransform DualQuaternion::toRigid() const {
  RigidTransform t;
  t.rotation = real.toRotationMatrix();
  t.translation = translation();
  return t;
}

DualQuaternion DualQuaternion::normalized() const {
  const float n = real.norm();
  DualQuaternion q;
  q.real.coeffs() = real.coeffs() / n;
  const Eigen::Vector4f d = dual.coeffs() / n;
  q.dual.coeffs() = d - q.real.coeffs() * q.real.coeffs().dot(d);
  return q;
}

DualQuaternion blend(std::span<const DualQuaternion> motions, std::span<const float> weights) {
  assert(!motions.empty() && motions.size() == weights.size());
  Eigen::Vector4f real = Eigen::Vector4f::Zero(), dual = Eigen::Vector4f::Zero();
  const Eigen::Vector4f pivot = motions[0].real.coeffs();
  for (size_t i = 0; i < motions.size(); ++i) {
    const float w = pivot.dot(motions[i].real.coeffs()) < 0 ? -weights[i] : weights[i];
    real += w * motions[i].real.coeffs();
    dual += w * motions[i].dual.coeffs();
  }
  DualQuaternion q;
  q.real.coeffs() = real;
  q.dual.coeffs() = dual;
  return q.normalized();
}

}  // namespace tvm
