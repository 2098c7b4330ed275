#pragma once
// Which center a controller points at (Qt-free, room metres): the one nearest its tip within
// reach — a hand reaching into the body — else the first one its aim ray passes close to,
// for a center beyond reach. The aim pose's −z is the ray (OpenXR's aim convention).
#include "pipeline/model/geometry.h"
#include "widgets/xr/xr_view_math.h"

namespace tvm {

struct XrPickSettings {
  double reach = 0.08;      // metres from the tip
  double rayRadius = 0.02;  // metres from the ray: a center this close to it is hit
  double rayLength = 5;     // metres
};

struct XrPick {
  int center = -1;      // −1: none
  bool byRay = false;   // hit by the ray (beyond reach)
  double distance = 0;  // from the tip to the center along the ray, metres (for drawing it)
};

// `centers` in scene coordinates, standing in the room by `sceneToRoom`.
XrPick pickCenter(const Points& centers, const Similarity& sceneToRoom, const RigidPose& aim,
                  const XrPickSettings& settings);

}  // namespace tvm
