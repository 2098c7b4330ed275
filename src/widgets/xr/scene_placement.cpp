#include "widgets/xr/scene_placement.h"

#include <cmath>

namespace tvm {

double placementScale(const Eigen::AlignedBox3d& bounds, const PlacementSettings& settings) {
  const double height = bounds.sizes().y();
  const bool metres = height >= settings.minMetres && height <= settings.maxMetres;
  switch (settings.size) {
    case SceneSize::TrueSize:
      return 1;
    case SceneSize::FitHeight:
      break;
    case SceneSize::Auto:
      if (metres) return 1;
      break;
  }
  return height > 0 ? settings.fitHeight / height : 1;
}

Similarity placeOnFloor(const Eigen::AlignedBox3d& bounds, const PlacementSettings& settings,
                        const RigidPose& head) {
  Eigen::Vector3d forward = head.orientation * Eigen::Vector3d(0, 0, -1);
  forward.y() = 0;
  // Looking straight down or up: no horizontal direction, take the room's −z.
  forward = forward.norm() > 1e-6 ? forward.normalized() : Eigen::Vector3d(0, 0, -1);
  const double yaw = std::atan2(-forward.x(), -forward.z());  // the scene's +z to −forward
  const Eigen::Vector3d center = bounds.center();
  const Eigen::Vector3d anchor(center.x(), bounds.min().y(), center.z());
  const Eigen::Vector3d target =
      Eigen::Vector3d(head.position.x(), 0, head.position.z()) + settings.distance * forward;

  Similarity s;
  s.scale = placementScale(bounds, settings);
  s.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()));
  s.translation = target - s.scale * (s.rotation * anchor);
  return s;
}

}  // namespace tvm
