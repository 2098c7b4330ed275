#include "widgets/xr/xr_grab.h"

#include <cmath>
#include <limits>

namespace tvm {

namespace {

constexpr float kPressed = 0.5f;

bool pressed(float now, float before) {
  return now >= kPressed && before < kPressed;
}

}  // namespace

RigidEffector grabMotion(int32_t center, const Eigen::Vector3f& c, const RigidPose& start,
                         const RigidPose& now, const Similarity& sceneToRoom) {
  // The controller's motion in the room, D = now ∘ start⁻¹, seen in the scene: S⁻¹ ∘ D ∘ S.
  const Eigen::Quaterniond turn = now.orientation * start.orientation.conjugate();
  const Eigen::Vector3d cRoom = sceneToRoom.apply(c.cast<double>());
  const Eigen::Vector3d carried =
      turn * (cRoom - start.position) + now.position;  // where D takes the center
  const Eigen::Quaterniond turnInScene =
      sceneToRoom.rotation.conjugate() * turn * sceneToRoom.rotation;
  RigidEffector op;
  op.center = center;
  op.rotation = turnInScene.cast<float>();
  op.translation = (sceneToRoom.inverse().apply(carried) - c.cast<double>()).cast<float>();
  return op;
}

XrGrab::XrGrab(EditDocument& document, Callbacks callbacks)
    : document_(document), callbacks_(std::move(callbacks)) {
  if (!callbacks_.commit) callbacks_.commit = [](EditDocument& d) { d.commitDrag(); };
}

void XrGrab::setStroke(int frame, const Brush& brush, const CarrySettings& carry) {
  frame_ = frame;
  brush_ = brush;
  carry_ = carry;
}

void XrGrab::onInput(const XrInput& input, Similarity& sceneToRoom) {
  for (const Hand hand : {Hand::Left, Hand::Right}) {
    const XrHandState& now = input.hand(hand);
    const XrHandState& before = last_.hand(hand);
    if (!held_ && now.tracked && pressed(now.trigger, before.trigger)) grab(hand, now, sceneToRoom);
    if (!world_ && !held_ && now.tracked && pressed(now.squeeze, before.squeeze))
      world_ = WorldHeld{hand, now.grip, sceneToRoom};
  }
  if (held_) {
    const XrHandState& now = input.hand(held_->hand);
    if (now.trigger < kPressed) {
      release();
    } else if (now.tracked) {
      document_.updateDrag(
          grabMotion(held_->center, held_->position, held_->start, now.grip, sceneToRoom));
      if (callbacks_.previewChanged) callbacks_.previewChanged();
    }
  }
  if (world_) {
    const XrHandState& now = input.hand(world_->hand);
    if (now.squeeze < kPressed) {
      world_.reset();
    } else if (now.tracked) {
      // The scene follows the hand rigidly: placement' = D ∘ placement, D = now ∘ start⁻¹.
      const Eigen::Quaterniond turn = now.grip.orientation * world_->start.orientation.conjugate();
      const Similarity d{1, turn, now.grip.position - turn * world_->start.position};
      sceneToRoom = d * world_->placement;
    }
  }
  buttons(input);
  last_ = input;
}

void XrGrab::grab(Hand hand, const XrHandState& state, const Similarity& sceneToRoom) {
  if (document_.isDragging() || document_.isPainting()) return;
  // The tip in scene coordinates; the nearest center of the shown frame is grabbed.
  const Eigen::Vector3d tip = sceneToRoom.inverse().apply(state.aim.position);
  const Points centers = document_.session().centers(frame_);
  int best = -1;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < centers.rows(); ++i) {
    const double d = (centers.row(i).transpose().cast<double>() - tip).squaredNorm();
    if (d < bestDistance) bestDistance = d, best = static_cast<int>(i);
  }
  if (best < 0) return;
  RigidEffector still;
  still.center = best;
  if (!document_.beginDrag(document_.strokeOf(frame_, still, brush_, carry_))) return;
  document_.select(best);
  held_ = Held{hand, best, centers.row(best).transpose(), state.grip};
  if (callbacks_.pulse) callbacks_.pulse(hand, 0.5f, 0.05);
  if (callbacks_.previewChanged) callbacks_.previewChanged();
}

void XrGrab::release() {
  const Hand hand = held_->hand;
  held_.reset();
  callbacks_.commit(document_);
  if (callbacks_.pulse) callbacks_.pulse(hand, 0.8f, 0.1);
}

void XrGrab::cancel() {
  if (held_ && document_.isDragging()) document_.cancelDrag();
  held_.reset();
  world_.reset();
  last_ = XrInput();
}

void XrGrab::buttons(const XrInput& input) {
  if (held_) return;  // undo and redo wait for the grab to end
  for (const Hand hand : {Hand::Left, Hand::Right}) {
    const XrHandState& now = input.hand(hand);
    const XrHandState& before = last_.hand(hand);
    if (now.primary && !before.primary && document_.canUndo()) document_.undo();
    if (now.secondary && !before.secondary && document_.canRedo()) document_.redo();
  }
  // The right thumbstick: a frame per push past half way, the radius while held up or down.
  const Eigen::Vector2f stick = input.hand(Hand::Right).thumbstick;
  if (std::abs(stick.x()) < 0.5f) scrubCooldown_ = 0;
  if (std::abs(stick.x()) >= 0.5f && scrubCooldown_-- <= 0 && callbacks_.scrubFrames) {
    callbacks_.scrubFrames(stick.x() > 0 ? 1 : -1);
    scrubCooldown_ = 15;  // then one more frame every ~15 frames while held
  }
  if (std::abs(stick.y()) >= 0.2f && callbacks_.scaleRadius)
    callbacks_.scaleRadius(1.0f + 0.02f * stick.y());
}

}  // namespace tvm
