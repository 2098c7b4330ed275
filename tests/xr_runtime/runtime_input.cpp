// Paths, actions and bindings: the runtime plays the script's profile, else an Oculus Touch
// pair when the application suggested bindings for them (else a khr/simple_controller pair),
// reading each bound source's value from the script ("right/trigger") at the frame of the last
// xrSyncActions.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "test_runtime.h"

namespace tvm::xrtest {

XrPath internPath(const std::string& path) {
  auto& paths = runtime().paths;
  for (size_t i = 0; i < paths.size(); ++i)
    if (paths[i] == path) return static_cast<XrPath>(i + 1);
  paths.push_back(path);
  return static_cast<XrPath>(paths.size());
}

const std::string& pathString(XrPath path) {
  static const std::string none;
  const auto& paths = runtime().paths;
  return path == XR_NULL_PATH || path > paths.size() ? none : paths[path - 1];
}

namespace {

int previousSyncedFrame = 0;

const char* const kTouch = "/interaction_profiles/oculus/touch_controller";
const char* const kSimple = "/interaction_profiles/khr/simple_controller";

XrPath currentProfile() {
  const Runtime& r = runtime();
  if (!r.script.profile.empty()) {
    const XrPath asked = internPath(r.script.profile);
    if (r.suggested.count(asked)) return asked;
  }
  const XrPath touch = internPath(kTouch);
  return r.suggested.count(touch) ? touch : internPath(kSimple);
}

// "/user/hand/right/input/trigger/value" → hand "right", source "trigger"; the click of a
// two-axis source keeps its name ("thumbstick/click"), so it is not read from the axes.
bool splitBinding(const std::string& path, std::string& hand, std::string& source) {
  const std::string prefix = "/user/hand/";
  if (path.rfind(prefix, 0) != 0) return false;
  const size_t handEnd = path.find('/', prefix.size());
  if (handEnd == std::string::npos) return false;
  hand = path.substr(prefix.size(), handEnd - prefix.size());
  const size_t sourceStart = path.find('/', handEnd + 1);
  if (sourceStart == std::string::npos) return false;
  const size_t sourceEnd = path.find('/', sourceStart + 1);
  source =
      path.substr(sourceStart + 1,
                  sourceEnd == std::string::npos ? std::string::npos : sourceEnd - sourceStart - 1);
  const bool twoAxes = source == "thumbstick" || source == "trackpad";
  if (twoAxes && sourceEnd != std::string::npos && path.substr(sourceEnd) == "/click")
    source += "/click";
  return true;
}

// The value of an action (for one hand, or all when subaction is null) at `frame`: the
// bound source with the largest magnitude; *bound says whether any source is bound.
Eigen::Vector2f actionValue(const Action* action, XrPath subaction, int frame, bool* bound) {
  Runtime& r = runtime();
  Eigen::Vector2f best = Eigen::Vector2f::Zero();
  *bound = false;
  const auto it = r.suggested.find(currentProfile());
  if (it == r.suggested.end()) return best;
  for (const XrActionSuggestedBinding& b : it->second) {
    if (reinterpret_cast<Action*>(b.action) != action) continue;
    std::string hand, source;
    if (!splitBinding(pathString(b.binding), hand, source)) continue;
    if (subaction != XR_NULL_PATH && pathString(subaction) != "/user/hand/" + hand) continue;
    *bound = true;
    const Eigen::Vector2f v = r.script.input(hand + "/" + source, frame);
    if (v.norm() > best.norm()) best = v;
  }
  return best;
}

XrResult stringToPath(XrInstance, const char* string, XrPath* path) {
  if (!string || string[0] != '/') return XR_ERROR_PATH_FORMAT_INVALID;
  *path = internPath(string);
  return XR_SUCCESS;
}

XrResult pathToString(XrInstance, XrPath path, uint32_t capacity, uint32_t* count, char* buffer) {
  const std::string& s = pathString(path);
  if (s.empty()) return XR_ERROR_PATH_INVALID;
  *count = static_cast<uint32_t>(s.size() + 1);
  if (capacity == 0) return XR_SUCCESS;
  if (capacity < *count) return XR_ERROR_SIZE_INSUFFICIENT;
  std::memcpy(buffer, s.c_str(), *count);
  return XR_SUCCESS;
}

XrResult createActionSet(XrInstance, const XrActionSetCreateInfo*, XrActionSet* set) {
  static int sets = 0;
  *set = reinterpret_cast<XrActionSet>(static_cast<uintptr_t>(0x5e7000 + ++sets));
  return XR_SUCCESS;
}

XrResult destroyActionSet(XrActionSet) {
  runtime().actions.clear();
  return XR_SUCCESS;
}

XrResult createAction(XrActionSet, const XrActionCreateInfo* info, XrAction* action) {
  if (runtime().attached) return XR_ERROR_ACTIONSETS_ALREADY_ATTACHED;
  auto a = std::make_unique<Action>();
  a->name = info->actionName;
  a->type = info->actionType;
  a->subactions.assign(info->subactionPaths, info->subactionPaths + info->countSubactionPaths);
  *action = reinterpret_cast<XrAction>(a.get());
  runtime().actions.push_back(std::move(a));
  return XR_SUCCESS;
}

XrResult destroyAction(XrAction) {
  return XR_SUCCESS;  // the set owns them
}

XrResult suggestBindings(XrInstance, const XrInteractionProfileSuggestedBinding* s) {
  if (runtime().attached) return XR_ERROR_ACTIONSETS_ALREADY_ATTACHED;
  runtime().suggested[s->interactionProfile].assign(
      s->suggestedBindings, s->suggestedBindings + s->countSuggestedBindings);
  return XR_SUCCESS;
}

XrResult attachActionSets(XrSession, const XrSessionActionSetsAttachInfo*) {
  Runtime& r = runtime();
  if (r.attached) return XR_ERROR_ACTIONSETS_ALREADY_ATTACHED;
  r.attached = true;
  r.profileChangedPending = true;
  logLine("profile.log", pathString(currentProfile()));
  return XR_SUCCESS;
}

XrResult currentInteractionProfile(XrSession, XrPath, XrInteractionProfileState* state) {
  state->interactionProfile = runtime().attached ? currentProfile() : XR_NULL_PATH;
  return XR_SUCCESS;
}

XrResult syncActions(XrSession, const XrActionsSyncInfo*) {
  Runtime& r = runtime();
  if (!r.attached) return XR_ERROR_ACTIONSET_NOT_ATTACHED;
  if (r.lost) return XR_ERROR_SESSION_LOST;
  previousSyncedFrame = r.syncedFrame;
  r.syncedFrame = std::max(0, r.waitedFrames - 1);
  return r.state == XR_SESSION_STATE_FOCUSED ? XR_SUCCESS : XR_SESSION_NOT_FOCUSED;
}

// Value now and at the previous sync, with whether the action is bound at all.
struct Sampled {
  Eigen::Vector2f now, before;
  bool bound;
};
Sampled sample(const XrActionStateGetInfo* info) {
  Sampled s;
  const auto* action = reinterpret_cast<const Action*>(info->action);
  const int frame = runtime().syncedFrame;
  s.now = actionValue(action, info->subactionPath, frame, &s.bound);
  s.before = actionValue(action, info->subactionPath, previousSyncedFrame, &s.bound);
  if (runtime().state != XR_SESSION_STATE_FOCUSED) s.bound = false;  // no input without focus
  return s;
}

XrTime syncTime() {
  return kFirstDisplay + runtime().syncedFrame * kFramePeriod;
}

XrResult stateBoolean(XrSession, const XrActionStateGetInfo* info, XrActionStateBoolean* state) {
  const Sampled s = sample(info);
  const bool now = s.now.x() > 0.5f, before = s.before.x() > 0.5f;
  state->isActive = s.bound;
  state->currentState = s.bound && now;
  state->changedSinceLastSync = s.bound && now != before;
  state->lastChangeTime = syncTime();
  return XR_SUCCESS;
}

XrResult stateFloat(XrSession, const XrActionStateGetInfo* info, XrActionStateFloat* state) {
  const Sampled s = sample(info);
  state->isActive = s.bound;
  state->currentState = s.bound ? s.now.x() : 0;
  state->changedSinceLastSync = s.bound && s.now.x() != s.before.x();
  state->lastChangeTime = syncTime();
  return XR_SUCCESS;
}

XrResult stateVector2(XrSession, const XrActionStateGetInfo* info, XrActionStateVector2f* state) {
  const Sampled s = sample(info);
  state->isActive = s.bound;
  state->currentState = s.bound ? XrVector2f{s.now.x(), s.now.y()} : XrVector2f{0, 0};
  state->changedSinceLastSync = s.bound && s.now != s.before;
  state->lastChangeTime = syncTime();
  return XR_SUCCESS;
}

XrResult statePose(XrSession, const XrActionStateGetInfo* info, XrActionStatePose* state) {
  bool bound = false;
  actionValue(reinterpret_cast<const Action*>(info->action), info->subactionPath, 0, &bound);
  state->isActive = bound && runtime().state == XR_SESSION_STATE_FOCUSED;
  return XR_SUCCESS;
}

XrResult createActionSpace(XrSession, const XrActionSpaceCreateInfo* info, XrSpace* space) {
  auto s = std::make_unique<Space>();
  s->kind = Space::Kind::Action;
  s->action = reinterpret_cast<Action*>(info->action);
  s->subaction = info->subactionPath;
  s->offset = info->poseInActionSpace;
  *space = reinterpret_cast<XrSpace>(s.get());
  runtime().spaces.push_back(std::move(s));
  return XR_SUCCESS;
}

XrResult applyHaptic(XrSession, const XrHapticActionInfo* info, const XrHapticBaseHeader* h) {
  if (h->type != XR_TYPE_HAPTIC_VIBRATION) return XR_ERROR_VALIDATION_FAILURE;
  const auto* v = reinterpret_cast<const XrHapticVibration*>(h);
  std::ostringstream line;
  line << runtime().syncedFrame << " " << pathString(info->subactionPath) << " " << v->amplitude
       << " " << v->duration;
  logLine("haptics.log", line.str());
  return XR_SUCCESS;
}

XrResult stopHaptic(XrSession, const XrHapticActionInfo*) {
  return XR_SUCCESS;
}

XrResult boundSources(XrSession, const XrBoundSourcesForActionEnumerateInfo*, uint32_t,
                      uint32_t* count, XrPath*) {
  *count = 0;
  return XR_SUCCESS;
}

XrResult localizedName(XrSession, const XrInputSourceLocalizedNameGetInfo*, uint32_t capacity,
                       uint32_t* count, char* buffer) {
  *count = 1;
  if (capacity >= 1) buffer[0] = '\0';
  return XR_SUCCESS;
}

}  // namespace

PFN_xrStringToPath xrStringToPath_impl = stringToPath;
PFN_xrPathToString xrPathToString_impl = pathToString;
PFN_xrCreateActionSet xrCreateActionSet_impl = createActionSet;
PFN_xrDestroyActionSet xrDestroyActionSet_impl = destroyActionSet;
PFN_xrCreateAction xrCreateAction_impl = createAction;
PFN_xrDestroyAction xrDestroyAction_impl = destroyAction;
PFN_xrSuggestInteractionProfileBindings xrSuggestInteractionProfileBindings_impl = suggestBindings;
PFN_xrAttachSessionActionSets xrAttachSessionActionSets_impl = attachActionSets;
PFN_xrGetCurrentInteractionProfile xrGetCurrentInteractionProfile_impl = currentInteractionProfile;
PFN_xrSyncActions xrSyncActions_impl = syncActions;
PFN_xrGetActionStateBoolean xrGetActionStateBoolean_impl = stateBoolean;
PFN_xrGetActionStateFloat xrGetActionStateFloat_impl = stateFloat;
PFN_xrGetActionStateVector2f xrGetActionStateVector2f_impl = stateVector2;
PFN_xrGetActionStatePose xrGetActionStatePose_impl = statePose;
PFN_xrCreateActionSpace xrCreateActionSpace_impl = createActionSpace;
PFN_xrApplyHapticFeedback xrApplyHapticFeedback_impl = applyHaptic;
PFN_xrStopHapticFeedback xrStopHapticFeedback_impl = stopHaptic;
PFN_xrEnumerateBoundSourcesForAction xrEnumerateBoundSourcesForAction_impl = boundSources;
PFN_xrGetInputSourceLocalizedName xrGetInputSourceLocalizedName_impl = localizedName;

}  // namespace tvm::xrtest
