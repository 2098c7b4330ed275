#pragma once
// What the controllers do to the edit document (Qt-free): the trigger grabs the center
// nearest the controller's tip and, while held, the controller's motion since the grab —
// translation and rotation — is one RigidEffector previewed live through the document's
// drag (beginDrag / updateDrag); release commits it (the same history as the desktop's, so
// undo is one), a lost session cancels it. The squeeze grabs the world (moves and turns the
// scene's placement); the primary and secondary buttons undo and redo; the thumbstick
// scrubs frames (left-right) and changes the brush radius (up-down).
#include <functional>
#include <optional>

#include "pipeline/edit/edit_document.h"
#include "widgets/xr/xr_input.h"

namespace tvm {

// The document-side edit of a controller moving from `start` to `now` (room poses) while
// holding `center` at scene position `c`, the scene standing in the room by `sceneToRoom`:
// the rotation is the controller's turn seen in scene coordinates, the translation where the
// center is carried to minus where it was. Not normalized, so a scripted turn stays exact.
RigidEffector grabMotion(int32_t center, const Eigen::Vector3f& c, const RigidPose& start,
                         const RigidPose& now, const Similarity& sceneToRoom);

class XrGrab {
 public:
  struct Callbacks {
    // Commits the closed drag's stroke (the GUI: on its worker). Default: commitDrag here.
    std::function<void(EditDocument&)> commit;
    std::function<void()> previewChanged;            // the drag's preview moved
    std::function<void(int)> scrubFrames;            // ±1 frame
    std::function<void(float)> scaleRadius;          // multiply the brush radius by this
    std::function<void(Hand, float, double)> pulse;  // haptics
  };

  XrGrab(EditDocument& document, Callbacks callbacks);
  void setStroke(int frame, const Brush& brush, const CarrySettings& carry);
  // One frame of input; `sceneToRoom` may be changed by a world grab.
  void onInput(const XrInput& input, Similarity& sceneToRoom);
  // The session ended or was lost: an open grab is cancelled, nothing changes.
  void cancel();
  bool isGrabbing() const { return held_.has_value(); }
  int grabbedCenter() const { return held_ ? held_->center : -1; }

 private:
  struct Held {
    Hand hand;
    int32_t center;
    Eigen::Vector3f position;  // the center in the scene at the grab
    RigidPose start;           // the grip in the room at the grab
  };
  struct WorldHeld {
    Hand hand;
    RigidPose start;
    Similarity placement;
  };
  void grab(Hand hand, const XrHandState& state, const Similarity& sceneToRoom);
  void release();
  void buttons(const XrInput& input);

  EditDocument& document_;
  Callbacks callbacks_;
  int frame_ = 0;
  Brush brush_;
  CarrySettings carry_;
  std::optional<Held> held_;
  std::optional<WorldHeld> world_;
  XrInput last_;
  int scrubCooldown_ = 0;
};

}  // namespace tvm
