#include "widgets/xr/xr_grab.h"

#include <algorithm>
#include <cmath>

#include "widgets/xr/xr_world_grab.h"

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

XrGrab::XrGrab(XrEditTarget& target, Callbacks callbacks, XrGrabSettings settings)
    : target_(target), callbacks_(std::move(callbacks)), settings_(settings) {}

void XrGrab::onInput(const XrInput& input, Similarity& sceneToRoom) {
  if (!hasLast_) last_ = input, hasLast_ = true;  // no press "happened" before the first frame
  for (const Hand hand : {Hand::Left, Hand::Right}) {
    const XrHandState& now = input.hand(hand);
    const XrHandState& before = last_.hand(hand);
    if (!held_ && !world_ && now.tracked && pressed(now.trigger, before.trigger))
      grab(hand, now, sceneToRoom);
  }
  if (held_) {
    const XrHandState& now = input.hand(held_->hand);
    if (now.trigger < kPressed) {
      release();
    } else if (now.tracked) {
      target_.updateGrab(
          grabMotion(held_->center, held_->position, held_->start, now.grip, sceneToRoom));
    }
  }
  if (!held_) holdWorld(input, sceneToRoom);
  point(input, sceneToRoom);
  buttons(input);
  thumbstick(input);
  last_ = input;
}

void XrGrab::grab(Hand hand, const XrHandState& state, const Similarity& sceneToRoom) {
  if (!target_.canEdit()) return;
  const Points centers = target_.centers();
  const XrPick pick = pickCenter(centers, sceneToRoom, state.aim, settings_.pick);
  if (pick.center < 0 || !target_.beginGrab(pick.center)) return;
  held_ = Held{hand, pick.center, centers.row(pick.center).transpose(), state.grip};
  if (callbacks_.pulse) callbacks_.pulse(hand, 0.5f, 0.05);
}

void XrGrab::release() {
  const Hand hand = held_->hand;
  held_.reset();
  switch (target_.endGrab()) {
    case XrEditTarget::Commit::Done:
      if (callbacks_.pulse) callbacks_.pulse(hand, 0.8f, 0.1);
      break;
    case XrEditTarget::Commit::Running:
      pendingPulse_ = hand;
      break;
    case XrEditTarget::Commit::None:
      break;
  }
}

void XrGrab::commitFinished(bool committed) {
  if (pendingPulse_ && committed && callbacks_.pulse) callbacks_.pulse(*pendingPulse_, 0.8f, 0.1);
  pendingPulse_.reset();
}

void XrGrab::cancel() {
  if (held_) target_.cancelGrab();
  held_.reset();
  world_.reset();
  if (hovered_ >= 0) target_.hover(-1);
  hovered_ = -1;
  pointed_[0] = pointed_[1] = XrPick();
  hasLast_ = false;
}

// Each hand joins the hold on its squeeze and leaves when it lets go; whenever the hands
// holding change, the hold starts again from where the scene is.
void XrGrab::holdWorld(const XrInput& input, Similarity& sceneToRoom) {
  bool changed = false;
  WorldHeld next = world_.value_or(WorldHeld{});
  for (const int h : {0, 1}) {
    const XrHandState& now = input.hands[h];
    if (!next.holding[h] && now.tracked && pressed(now.squeeze, last_.hands[h].squeeze))
      next.holding[h] = changed = true;
    else if (next.holding[h] && now.squeeze < kPressed)
      next.holding[h] = false, changed = true;
  }
  if (!next.holding[0] && !next.holding[1]) {
    world_.reset();
    return;
  }
  if (changed || !world_) {
    next.placement = sceneToRoom;
    for (const int h : {0, 1})
      next.grips[h] = input.hands[h].grip;
    world_ = next;
    return;
  }
  const XrHandState& left = input.hands[0];
  const XrHandState& right = input.hands[1];
  if (world_->holding[0] && world_->holding[1]) {
    if (left.tracked && right.tracked)
      sceneToRoom =
          twoHandPlacement(world_->placement, world_->grips[0].position, world_->grips[1].position,
                           left.grip.position, right.grip.position);
  } else {
    const int h = world_->holding[0] ? 0 : 1;
    if (input.hands[h].tracked)
      sceneToRoom = oneHandPlacement(world_->placement, world_->grips[h], input.hands[h].grip);
  }
}

// The center each hand points at; the right hand's (else the left's) is the hovered one.
void XrGrab::point(const XrInput& input, const Similarity& sceneToRoom) {
  pointed_[0] = pointed_[1] = XrPick();
  int hovered = -1;
  if (held_) {
    hovered = held_->center;
  } else if (!world_) {
    const Points centers = target_.centers();
    for (const int h : {1, 0}) {
      if (!input.hands[h].tracked) continue;
      pointed_[h] = pickCenter(centers, sceneToRoom, input.hands[h].aim, settings_.pick);
      if (hovered < 0) hovered = pointed_[h].center;
    }
  }
  if (hovered == hovered_) return;
  hovered_ = hovered;
  target_.hover(hovered);
}

void XrGrab::buttons(const XrInput& input) {
  for (const Hand hand : {Hand::Left, Hand::Right}) {
    const XrHandState& now = input.hand(hand);
    const XrHandState& before = last_.hand(hand);
    if (now.stickClick && !before.stickClick && callbacks_.recentre) callbacks_.recentre();
    if (held_) continue;  // undo and redo wait for the grab to end
    if (now.primary && !before.primary) target_.undo();
    if (now.secondary && !before.secondary) target_.redo();
  }
}

// The right thumbstick: a frame per push past half way (again every scrubRepeatSeconds while
// held), the radius at a rate while it is held up or down.
void XrGrab::thumbstick(const XrInput& input) {
  if (held_) return;  // a frame change would end the grab
  const Eigen::Vector2f stick = input.hand(Hand::Right).thumbstick;
  const Eigen::Vector2f before = last_.hand(Hand::Right).thumbstick;
  if (std::abs(stick.x()) >= 0.5f) {
    const bool push = std::abs(before.x()) < 0.5f || (stick.x() > 0) != (before.x() > 0);
    if (push || input.seconds >= nextScrub_) {
      target_.stepFrames(stick.x() > 0 ? 1 : -1);
      nextScrub_ = input.seconds + settings_.scrubRepeatSeconds;
    }
  }
  const double dt = std::clamp(input.seconds - last_.seconds, 0.0, 0.1);
  if (std::abs(stick.y()) >= 0.2f && dt > 0)
    target_.scaleBrushRadius(std::exp2(stick.y() * dt / settings_.radiusDoublingSeconds));
}

}  // namespace tvm
