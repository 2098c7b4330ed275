#include "widgets/xr/xr_view_math.h"

#include <cassert>
#include <cmath>

namespace tvm {

RigidPose RigidPose::inverse() const {
  const Eigen::Quaterniond q = orientation.conjugate();
  return {q, -(q * position)};
}

RigidPose RigidPose::operator*(const RigidPose& other) const {
  return {(orientation * other.orientation).normalized(), apply(other.position)};
}

Eigen::Matrix4d viewMatrix(const RigidPose& eye) {
  const RigidPose inv = eye.inverse();
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = inv.orientation.toRotationMatrix();
  m.topRightCorner<3, 1>() = inv.position;
  return m;
}

Eigen::Matrix4d projectionFromFov(const FovAngles& fov, double nearZ, double farZ) {
  assert(nearZ > 0 && farZ > nearZ);
  // Written in the tangents of the angles (the frustum at unit distance), so the near plane
  // only enters the depth rows.
  const double l = std::tan(fov.left), r = std::tan(fov.right);
  const double u = std::tan(fov.up), d = std::tan(fov.down);
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = 2 / (r - l);
  p(0, 2) = (r + l) / (r - l);
  p(1, 1) = 2 / (u - d);
  p(1, 2) = (u + d) / (u - d);
  p(2, 2) = -(farZ + nearZ) / (farZ - nearZ);
  p(2, 3) = -2 * farZ * nearZ / (farZ - nearZ);
  p(3, 2) = -1;
  return p;
}

Similarity Similarity::inverse() const {
  const Eigen::Quaterniond q = rotation.conjugate();
  return {1 / scale, q, -(q * translation) / scale};
}

Similarity Similarity::operator*(const Similarity& other) const {
  return {scale * other.scale, (rotation * other.rotation).normalized(), apply(other.translation)};
}

Eigen::Matrix4d Similarity::matrix() const {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = scale * rotation.toRotationMatrix();
  m.topRightCorner<3, 1>() = translation;
  return m;
}

EyeCamera eyeCameraInScene(const RigidPose& eyeInRoom, const FovAngles& fov,
                           const Similarity& sceneToRoom, double nearMetres, double farMetres) {
  // view · sceneToRoom = S(s) · view' with view' rigid (a uniform scale commutes with the
  // rotations), and a projection of s·y is that of y with near and far divided by s.
  const Similarity roomToScene = sceneToRoom.inverse();
  const Eigen::Quaterniond turn = roomToScene.rotation * eyeInRoom.orientation;
  EyeCamera c;
  c.position = roomToScene.apply(eyeInRoom.position);
  c.direction = turn * Eigen::Vector3d(0, 0, -1);
  c.up = turn * Eigen::Vector3d(0, 1, 0);
  c.projection =
      projectionFromFov(fov, nearMetres / sceneToRoom.scale, farMetres / sceneToRoom.scale);
  return c;
}

}  // namespace tvm
