#pragma once
// The camera math of VR mode, free of Qt, VTK and OpenXR types so it can be tested against
// closed forms: an OpenXR pose (view space → reference space) gives the view matrix, the
// four FOV angles give an asymmetric (off-axis) perspective projection, and a similarity
// (the scene's placement in the room) turns an eye in the room into a rigid camera in scene
// coordinates — so VTK draws the scene untouched, the room's scale folded into the camera.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tvm {

// A rigid pose: x_reference = orientation · x_local + position (OpenXR's XrPosef).
struct RigidPose {
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d position = Eigen::Vector3d::Zero();

  Eigen::Vector3d apply(const Eigen::Vector3d& x) const { return orientation * x + position; }
  RigidPose inverse() const;
  RigidPose operator*(const RigidPose& other) const;  // this ∘ other
};

// OpenXR's XrFovf: radians, left and down usually negative, measured from the view's −z.
struct FovAngles {
  double left = 0, right = 0, up = 0, down = 0;
};

// World (reference space) → eye: the inverse of the eye's pose, as a 4×4 matrix.
Eigen::Matrix4d viewMatrix(const RigidPose& eye);
// OpenGL clip space (depth −1 … 1) of the frustum through the four angles, near and far in
// the eye's units (> 0).
Eigen::Matrix4d projectionFromFov(const FovAngles& fov, double nearZ, double farZ);

// x_room = scale · rotation · x_scene + translation (how the scene stands in the room).
struct Similarity {
  double scale = 1;
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  Eigen::Vector3d apply(const Eigen::Vector3d& x) const {
    return scale * (rotation * x) + translation;
  }
  Similarity inverse() const;
  Similarity operator*(const Similarity& other) const;  // this ∘ other
  Eigen::Matrix4d matrix() const;
};

// One eye as a camera in scene coordinates (what a vtkCamera takes): position, view
// direction and view-up from the pose, and the projection with near and far given in metres
// of the room turned into scene units. projection · lookAt(position, direction, up) equals
// projectionFromFov · viewMatrix(eye) · sceneToRoom.matrix() up to a positive factor.
struct EyeCamera {
  Eigen::Vector3d position, direction, up;
  Eigen::Matrix4d projection;
};
EyeCamera eyeCameraInScene(const RigidPose& eyeInRoom, const FovAngles& fov,
                           const Similarity& sceneToRoom, double nearMetres, double farMetres);

}  // namespace tvm
