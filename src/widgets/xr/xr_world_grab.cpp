#include "widgets/xr/xr_world_grab.h"

#include <cmath>

namespace tvm {

Similarity oneHandPlacement(const Similarity& atGrab, const RigidPose& gripAtGrab,
                            const RigidPose& gripNow) {
  const Eigen::Quaterniond turn = gripNow.orientation * gripAtGrab.orientation.conjugate();
  const Similarity d{1, turn, gripNow.position - turn * gripAtGrab.position};
  return d * atGrab;
}

Similarity twoHandPlacement(const Similarity& atGrab, const Eigen::Vector3d& leftAtGrab,
                            const Eigen::Vector3d& rightAtGrab, const Eigen::Vector3d& leftNow,
                            const Eigen::Vector3d& rightNow) {
  const Eigen::Vector3d before = rightAtGrab - leftAtGrab, now = rightNow - leftNow;
  const double k = before.norm() > 1e-3 ? now.norm() / before.norm() : 1.0;
  // The turn about +y that takes the horizontal part of `before` to that of `now`.
  const double a = before.x() * now.x() + before.z() * now.z();
  const double b = before.z() * now.x() - before.x() * now.z();
  const double theta = std::hypot(a, b) > 1e-12 ? std::atan2(b, a) : 0.0;
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()));
  const Eigen::Vector3d from = 0.5 * (leftAtGrab + rightAtGrab);
  const Eigen::Vector3d to = 0.5 * (leftNow + rightNow);
  const Similarity d{k, turn, to - k * (turn * from)};
  return d * atGrab;
}

}  // namespace tvm
