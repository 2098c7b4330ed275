#include "widgets/xr/xr_pick.h"

#include <limits>

namespace tvm {

XrPick pickCenter(const Points& centers, const Similarity& sceneToRoom, const RigidPose& aim,
                  const XrPickSettings& settings) {
  const Eigen::Vector3d tip = aim.position;
  const Eigen::Vector3d ray = aim.orientation.normalized() * Eigen::Vector3d(0, 0, -1);
  XrPick near, hit;
  double nearest = settings.reach * settings.reach;
  double first = std::numeric_limits<double>::infinity();
  const double ray2 = settings.rayRadius * settings.rayRadius;
  for (Eigen::Index i = 0; i < centers.rows(); ++i) {
    const Eigen::Vector3d d = sceneToRoom.apply(centers.row(i).transpose().cast<double>()) - tip;
    const double along = d.dot(ray);
    if (d.squaredNorm() <= nearest) {
      nearest = d.squaredNorm();
      near = {static_cast<int>(i), false, along};
    }
    // The ray: in front of the tip, within its length, and passing close enough.
    if (along > 0 && along <= settings.rayLength && along < first &&
        (d - along * ray).squaredNorm() <= ray2) {
      first = along;
      hit = {static_cast<int>(i), true, along};
    }
  }
  return near.center >= 0 ? near : hit;
}

}  // namespace tvm
