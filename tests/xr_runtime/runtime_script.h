#pragma once
// What the test runtime plays: the headset's views and the head and controller poses and
// inputs per frame, read from the file TVM_XR_TEST_SCRIPT names (one command a line, '#'
// comments; a keyed value holds from its frame on):
//   resolution W H                        per-eye image size (default 160 120)
//   eye_distance D                        metres between the eyes (default 0.064)
//   fov EYE L R U D                       radians, EYE 0 (left) or 1 (right)
//   pose NAME FRAME px py pz qx qy qz qw  NAME head, left or right (controller grip = aim)
//   input HAND/SOURCE FRAME X [Y]         e.g. right/trigger 10 1; right/thumbstick 3 0.5 0;
//                                         right/thumbstick/click 40 1 (a button is down > 0.5)
//   profile NAME                          play this interaction profile (e.g.
//   valve/index_controller)
//                                         when the application suggested bindings for it
//   exit FRAME                            the runtime asks to leave at FRAME
//   lose FRAME                            the session is lost at FRAME
// Frame n is the n-th xrWaitFrame (from 0); a pose or input is looked up by the predicted
// display time, so what the application locates for a frame is that frame's line.
#include <openxr/openxr.h>

#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

namespace tvm::xrtest {

struct ScriptPose {
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  Eigen::Vector3f position = Eigen::Vector3f::Zero();
};

struct Script {
  uint32_t width = 160, height = 120;
  float eyeDistance = 0.064f;
  XrFovf fov[2] = {{-0.90f, 0.70f, 0.75f, -0.85f}, {-0.70f, 0.90f, 0.75f, -0.85f}};
  std::map<std::string, std::vector<std::pair<int, ScriptPose>>> poses;
  std::map<std::string, std::vector<std::pair<int, Eigen::Vector2f>>> inputs;
  std::string profile;  // "/interaction_profiles/…", empty: Touch when suggested, else simple
  int exitAt = -1, loseAt = -1;

  ScriptPose pose(const std::string& name, int frame) const;        // identity when never given
  Eigen::Vector2f input(const std::string& name, int frame) const;  // zero when never given
};

// Reads TVM_XR_TEST_SCRIPT (defaults when unset); throws std::runtime_error naming the line.
Script readScript();

}  // namespace tvm::xrtest
