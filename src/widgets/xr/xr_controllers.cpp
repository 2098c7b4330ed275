#include "widgets/xr/xr_controllers.h"

#include <cstdio>
#include <string>
#include <vector>

#include "widgets/xr/xr_connection.h"

namespace tvm {

namespace {

RigidPose toPose(const XrPosef& p) {
  RigidPose r;
  r.orientation =
      Eigen::Quaterniond(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z);
  r.position = {p.position.x, p.position.y, p.position.z};
  return r;
}

}  // namespace

XrControllers::XrControllers(const XrConnection& connection, XrSession session)
    : instance_(connection.instance()), session_(session) {
  XrActionSetCreateInfo info{};
  info.type = XR_TYPE_ACTION_SET_CREATE_INFO;
  std::snprintf(info.actionSetName, XR_MAX_ACTION_SET_NAME_SIZE, "editing");
  std::snprintf(info.localizedActionSetName, XR_MAX_LOCALIZED_ACTION_SET_NAME_SIZE, "Editing");
  check(instance_, xrCreateActionSet(instance_, &info, &set_), "xrCreateActionSet");
  hands_[0] = path("/user/hand/left");
  hands_[1] = path("/user/hand/right");
  grip_ = createAction("grip_pose", "Grip pose", XR_ACTION_TYPE_POSE_INPUT);
  aim_ = createAction("aim_pose", "Aim pose", XR_ACTION_TYPE_POSE_INPUT);
  trigger_ = createAction("grab", "Grab a center", XR_ACTION_TYPE_FLOAT_INPUT);
  squeeze_ = createAction("grab_world", "Grab the world", XR_ACTION_TYPE_FLOAT_INPUT);
  thumbstick_ = createAction("scrub", "Scrub frames / brush radius", XR_ACTION_TYPE_VECTOR2F_INPUT);
  primary_ = createAction("undo", "Undo", XR_ACTION_TYPE_BOOLEAN_INPUT);
  secondary_ = createAction("redo", "Redo", XR_ACTION_TYPE_BOOLEAN_INPUT);
  recentre_ = createAction("recentre", "Recentre the scene", XR_ACTION_TYPE_BOOLEAN_INPUT);
  haptic_ = createAction("haptic", "Haptic pulse", XR_ACTION_TYPE_VIBRATION_OUTPUT);
  suggestBindings();

  for (int h = 0; h < 2; ++h) {
    XrActionSpaceCreateInfo space{};
    space.type = XR_TYPE_ACTION_SPACE_CREATE_INFO;
    space.subactionPath = hands_[h];
    space.poseInActionSpace.orientation.w = 1;
    space.action = grip_;
    check(instance_, xrCreateActionSpace(session_, &space, &gripSpace_[h]), "xrCreateActionSpace");
    space.action = aim_;
    check(instance_, xrCreateActionSpace(session_, &space, &aimSpace_[h]), "xrCreateActionSpace");
  }
  XrSessionActionSetsAttachInfo attach{};
  attach.type = XR_TYPE_SESSION_ACTION_SETS_ATTACH_INFO;
  attach.countActionSets = 1;
  attach.actionSets = &set_;
  check(instance_, xrAttachSessionActionSets(session_, &attach), "xrAttachSessionActionSets");
}

XrControllers::~XrControllers() {
  for (XrSpace s : {gripSpace_[0], gripSpace_[1], aimSpace_[0], aimSpace_[1]})
    if (s != XR_NULL_HANDLE) xrDestroySpace(s);
  if (set_ != XR_NULL_HANDLE) xrDestroyActionSet(set_);  // and its actions
}

XrPath XrControllers::path(const char* text) const {
  XrPath p = XR_NULL_PATH;
  check(instance_, xrStringToPath(instance_, text, &p), text);
  return p;
}

XrAction XrControllers::createAction(const char* name, const char* localized, XrActionType type) {
  XrActionCreateInfo info{};
  info.type = XR_TYPE_ACTION_CREATE_INFO;
  std::snprintf(info.actionName, XR_MAX_ACTION_NAME_SIZE, "%s", name);
  std::snprintf(info.localizedActionName, XR_MAX_LOCALIZED_ACTION_NAME_SIZE, "%s", localized);
  info.actionType = type;
  info.countSubactionPaths = 2;
  info.subactionPaths = hands_;
  XrAction action = XR_NULL_HANDLE;
  check(instance_, xrCreateAction(set_, &info, &action), "xrCreateAction");
  return action;
}

void XrControllers::suggest(const char* profile,
                            const std::vector<std::pair<XrAction, const char*>>& bindings) {
  std::vector<XrActionSuggestedBinding> b;
  for (const char* hand : {"/user/hand/left", "/user/hand/right"})
    for (const auto& [action, source] : bindings) {
      // Left-hand buttons are X and Y on a Touch controller, A and B on the right.
      std::string s = source;
      const bool left = std::string(hand).find("left") != std::string::npos;
      if (left && s.rfind("/input/a/", 0) == 0) s.replace(0, 9, "/input/x/");
      if (left && s.rfind("/input/b/", 0) == 0) s.replace(0, 9, "/input/y/");
      b.push_back({action, path((std::string(hand) + s).c_str())});
    }
  XrInteractionProfileSuggestedBinding suggested{};
  suggested.type = XR_TYPE_INTERACTION_PROFILE_SUGGESTED_BINDING;
  suggested.interactionProfile = path(profile);
  suggested.countSuggestedBindings = static_cast<uint32_t>(b.size());
  suggested.suggestedBindings = b.data();
  check(instance_, xrSuggestInteractionProfileBindings(instance_, &suggested), profile);
}

void XrControllers::suggestBindings() {
  const std::pair<XrAction, const char*> poses[] = {
      {grip_, "/input/grip/pose"}, {aim_, "/input/aim/pose"}, {haptic_, "/output/haptic"}};
  auto with = [&](std::vector<std::pair<XrAction, const char*>> rest) {
    rest.insert(rest.begin(), std::begin(poses), std::end(poses));
    return rest;
  };
  // The simple controller has one button (select) and a menu button: grab and undo.
  suggest("/interaction_profiles/khr/simple_controller",
          with({{trigger_, "/input/select/click"}, {primary_, "/input/menu/click"}}));
  suggest("/interaction_profiles/oculus/touch_controller",
          with({{trigger_, "/input/trigger/value"},
                {squeeze_, "/input/squeeze/value"},
                {thumbstick_, "/input/thumbstick"},
                {primary_, "/input/a/click"},
                {secondary_, "/input/b/click"},
                {recentre_, "/input/thumbstick/click"}}));
  suggest("/interaction_profiles/valve/index_controller",
          with({{trigger_, "/input/trigger/value"},
                {squeeze_, "/input/squeeze/value"},
                {thumbstick_, "/input/thumbstick"},
                {primary_, "/input/a/click"},
                {secondary_, "/input/b/click"},
                {recentre_, "/input/thumbstick/click"}}));
  // The Vive wand: trackpad for the thumbstick (its click recentres), menu undoes (it has no
  // second button).
  suggest("/interaction_profiles/htc/vive_controller",
          with({{trigger_, "/input/trigger/value"},
                {squeeze_, "/input/squeeze/click"},
                {thumbstick_, "/input/trackpad"},
                {primary_, "/input/menu/click"},
                {recentre_, "/input/trackpad/click"}}));
}

bool XrControllers::sync(XrSpace space, XrTime time, XrInput& input) {
  const XrActiveActionSet active{set_, XR_NULL_PATH};
  XrActionsSyncInfo sync{};
  sync.type = XR_TYPE_ACTIONS_SYNC_INFO;
  sync.countActiveActionSets = 1;
  sync.activeActionSets = &active;
  if (check(instance_, xrSyncActions(session_, &sync), "xrSyncActions") == XR_SESSION_NOT_FOCUSED)
    return false;
  for (int h = 0; h < 2; ++h) {
    XrHandState& hand = input.hands[h];
    XrActionStateGetInfo get{XR_TYPE_ACTION_STATE_GET_INFO, nullptr, XR_NULL_HANDLE, hands_[h]};
    auto number = [&](XrAction a) {
      get.action = a;
      XrActionStateFloat s{XR_TYPE_ACTION_STATE_FLOAT, nullptr, 0, XR_FALSE, 0, XR_FALSE};
      check(instance_, xrGetActionStateFloat(session_, &get, &s), "xrGetActionStateFloat");
      return s.isActive ? s.currentState : 0.0f;
    };
    auto button = [&](XrAction a) {
      get.action = a;
      XrActionStateBoolean s{
          XR_TYPE_ACTION_STATE_BOOLEAN, nullptr, XR_FALSE, XR_FALSE, 0, XR_FALSE};
      check(instance_, xrGetActionStateBoolean(session_, &get, &s), "xrGetActionStateBoolean");
      return s.isActive && s.currentState;
    };
    hand.trigger = number(trigger_);
    hand.squeeze = number(squeeze_);
    hand.primary = button(primary_);
    hand.secondary = button(secondary_);
    hand.stickClick = button(recentre_);
    get.action = thumbstick_;
    XrActionStateVector2f stick{
        XR_TYPE_ACTION_STATE_VECTOR2F, nullptr, {0, 0}, XR_FALSE, 0, XR_FALSE};
    check(instance_, xrGetActionStateVector2f(session_, &get, &stick), "xrGetActionStateVector2f");
    hand.thumbstick = stick.isActive ? Eigen::Vector2f(stick.currentState.x, stick.currentState.y)
                                     : Eigen::Vector2f::Zero();
    XrSpaceLocation grip{XR_TYPE_SPACE_LOCATION, nullptr, 0, {}};
    XrSpaceLocation aim{XR_TYPE_SPACE_LOCATION, nullptr, 0, {}};
    check(instance_, xrLocateSpace(gripSpace_[h], space, time, &grip), "xrLocateSpace");
    check(instance_, xrLocateSpace(aimSpace_[h], space, time, &aim), "xrLocateSpace");
    const XrSpaceLocationFlags valid =
        XR_SPACE_LOCATION_ORIENTATION_VALID_BIT | XR_SPACE_LOCATION_POSITION_VALID_BIT;
    hand.tracked = (grip.locationFlags & valid) == valid && (aim.locationFlags & valid) == valid;
    hand.grip = toPose(grip.pose);
    hand.aim = toPose(aim.pose);
  }
  return true;
}

void XrControllers::pulse(Hand hand, float amplitude, double seconds) {
  XrHapticVibration v{};
  v.type = XR_TYPE_HAPTIC_VIBRATION;
  v.amplitude = amplitude;
  v.duration = static_cast<XrDuration>(seconds * 1e9);
  v.frequency = XR_FREQUENCY_UNSPECIFIED;
  const XrHapticActionInfo info{XR_TYPE_HAPTIC_ACTION_INFO, nullptr, haptic_,
                                hands_[static_cast<int>(hand)]};
  check(instance_,
        xrApplyHapticFeedback(session_, &info, reinterpret_cast<const XrHapticBaseHeader*>(&v)),
        "xrApplyHapticFeedback");
}

}  // namespace tvm
