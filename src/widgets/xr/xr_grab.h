#pragma once
// What the controllers do to the edit (Qt-free), through an XrEditTarget (xr_edit_target.h):
//   trigger: grabs the center nearest the controller's tip within reach, else the first one
//     its ray hits (xr_pick.h); while held, the controller's motion since the grab —
//     translation and rotation — is one RigidEffector previewed live; release commits it
//     (one history with the desktop's), a lost session cancels it. A pulse on the grab and
//     when the commit is done. The center pointed at (not grabbed) is the hovered one, so
//     the falloff colours show around it as on the desktop;
//   squeeze: grabs the world — one hand moves and turns the scene, two hands scale it
//     (xr_world_grab.h);
//   primary / secondary button: undo / redo; thumbstick click: recentre;
//   right thumbstick left-right: the previous / next frame (a step per push, repeating while
//     held); up-down: the brush radius (full tilt doubles or halves it per second).
#include <functional>
#include <optional>

#include "widgets/xr/xr_edit_target.h"
#include "widgets/xr/xr_input.h"
#include "widgets/xr/xr_pick.h"

namespace tvm {

// The document-side edit of a controller moving from `start` to `now` (room poses) while
// holding `center` at scene position `c`, the scene standing in the room by `sceneToRoom`:
// the rotation is the controller's turn seen in scene coordinates, the translation where the
// center is carried to minus where it was. Not normalized, so a scripted turn stays exact.
RigidEffector grabMotion(int32_t center, const Eigen::Vector3f& c, const RigidPose& start,
                         const RigidPose& now, const Similarity& sceneToRoom);

struct XrGrabSettings {
  XrPickSettings pick;
  double radiusDoublingSeconds = 1.0;  // the stick full up doubles the radius in this time
  double scrubRepeatSeconds = 0.25;    // a held push steps again after this long
};

class XrGrab {
 public:
  struct Callbacks {
    std::function<void(Hand, float, double)> pulse;  // haptics: amplitude 0 … 1, seconds
    std::function<void()> recentre;
  };

  XrGrab(XrEditTarget& target, Callbacks callbacks, XrGrabSettings settings = {});
  // One frame of input; `sceneToRoom` may be changed by a world grab.
  void onInput(const XrInput& input, Similarity& sceneToRoom);
  // The commit a release left running is over (committed or not): the pulse, if it was.
  void commitFinished(bool committed);
  // The session ended or was lost: an open grab is cancelled, nothing changes.
  void cancel();
  bool isGrabbing() const { return held_.has_value(); }
  int grabbedCenter() const { return held_ ? held_->center : -1; }
  bool isHoldingWorld() const { return world_.has_value(); }
  // What each hand points at this frame (none while it grabs or holds the world).
  const XrPick& pointed(Hand hand) const { return pointed_[static_cast<int>(hand)]; }
  const XrGrabSettings& settings() const { return settings_; }

 private:
  struct Held {
    Hand hand;
    int32_t center;
    Eigen::Vector3f position;  // the center in the scene at the grab
    RigidPose start;           // the grip in the room at the grab
  };
  struct WorldHeld {
    bool holding[2] = {false, false};
    RigidPose grips[2];    // at the last change of hands
    Similarity placement;  // at the last change of hands
  };
  void grab(Hand hand, const XrHandState& state, const Similarity& sceneToRoom);
  void release();
  void holdWorld(const XrInput& input, Similarity& sceneToRoom);
  void point(const XrInput& input, const Similarity& sceneToRoom);
  void buttons(const XrInput& input);
  void thumbstick(const XrInput& input);

  XrEditTarget& target_;
  Callbacks callbacks_;
  XrGrabSettings settings_;
  std::optional<Held> held_;
  std::optional<WorldHeld> world_;
  std::optional<Hand> pendingPulse_;  // the hand whose release is committing
  XrPick pointed_[2];
  int hovered_ = -1;  // what this told the target, so the mouse's hover is left alone
  XrInput last_;
  bool hasLast_ = false;
  double nextScrub_ = 0;  // when a held push steps again (seconds)
};

}  // namespace tvm
