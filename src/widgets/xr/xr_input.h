#pragma once
// What the controllers said in one frame, in the room (STAGE or LOCAL space, metres): the
// XR presenter fills it from its actions, the grab logic reads it. Plain data, Qt-free.
#include <Eigen/Core>

#include "widgets/xr/xr_view_math.h"

namespace tvm {

enum class Hand { Left = 0, Right = 1 };

struct XrHandState {
  bool tracked = false;  // the grip and aim poses are valid
  RigidPose grip, aim;
  float trigger = 0, squeeze = 0;                        // 0 … 1
  Eigen::Vector2f thumbstick = Eigen::Vector2f::Zero();  // or trackpad, −1 … 1
  bool primary = false, secondary = false;               // A / X, B / Y (undo, redo)
  bool stickClick = false;  // the thumbstick (or trackpad) pressed in: recentre
};

struct XrInput {
  int frame = 0;       // frames rendered since the session began
  double seconds = 0;  // the frame's predicted display time (rates of held inputs)
  XrHandState hands[2];
  const XrHandState& hand(Hand h) const { return hands[static_cast<int>(h)]; }
};

}  // namespace tvm
