// The session: its lifecycle events, the frame loop, reference spaces and the scripted views.
#include <cstdio>
#include <cstring>
#include <sstream>

#include "test_runtime.h"

namespace tvm::xrtest {

namespace {

XrSession sessionHandle() {
  return reinterpret_cast<XrSession>(&runtime().binding);
}

void queue(XrSessionState state) {
  runtime().pendingStates.push_back(state);
}

// The state the session will be in once the queued events are read.
XrSessionState lastState() {
  const Runtime& r = runtime();
  return r.pendingStates.empty() ? r.state : r.pendingStates.back();
}

XrResult lostOr(XrResult ok) {
  return runtime().lost ? XR_ERROR_SESSION_LOST : ok;
}

XrResult createSession(XrInstance, const XrSessionCreateInfo* info, XrSession* session) {
  Runtime& r = runtime();
  if (r.session) return XR_ERROR_LIMIT_REACHED;
  if (!r.graphicsRequirementsAsked) return XR_ERROR_GRAPHICS_REQUIREMENTS_CALL_MISSING;
  const auto* binding = static_cast<const XrGraphicsBindingOpenGLXlibKHR*>(info->next);
  if (!binding || binding->type != XR_TYPE_GRAPHICS_BINDING_OPENGL_XLIB_KHR || !binding->xDisplay ||
      !binding->glxContext || !binding->glxDrawable)
    return XR_ERROR_GRAPHICS_DEVICE_INVALID;
  // The binding must name the context the application has current.
  if (glXGetCurrentContext() != binding->glxContext) return XR_ERROR_GRAPHICS_DEVICE_INVALID;
  r.binding = *binding;
  r.binding.next = nullptr;
  r.session = true;
  r.state = XR_SESSION_STATE_UNKNOWN;
  r.pendingStates.clear();
  queue(XR_SESSION_STATE_IDLE);
  queue(XR_SESSION_STATE_READY);
  *session = sessionHandle();
  return XR_SUCCESS;
}

XrResult destroySession(XrSession) {
  Runtime& r = runtime();
  r.session = r.running = r.attached = false;
  r.spaces.clear();
  r.swapchains.clear();  // textures go with the application's context
  r.pendingStates.clear();
  return XR_SUCCESS;
}

XrResult beginSession(XrSession, const XrSessionBeginInfo* info) {
  Runtime& r = runtime();
  if (r.running) return XR_ERROR_SESSION_RUNNING;
  if (r.state != XR_SESSION_STATE_READY) return XR_ERROR_SESSION_NOT_READY;
  if (info->primaryViewConfigurationType != XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO)
    return XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED;
  r.running = true;
  return XR_SUCCESS;
}

XrResult endSession(XrSession) {
  Runtime& r = runtime();
  if (!r.running) return XR_ERROR_SESSION_NOT_RUNNING;
  if (r.state != XR_SESSION_STATE_STOPPING) return XR_ERROR_SESSION_NOT_STOPPING;
  r.running = false;
  queue(XR_SESSION_STATE_IDLE);
  queue(XR_SESSION_STATE_EXITING);  // this runtime has no second round
  return XR_SUCCESS;
}

XrResult requestExitSession(XrSession) {
  Runtime& r = runtime();
  if (!r.running) return XR_ERROR_SESSION_NOT_RUNNING;
  r.exitRequested = true;
  stepDown();
  return XR_SUCCESS;
}

XrResult pollEvent(XrInstance, XrEventDataBuffer* buffer) {
  Runtime& r = runtime();
  if (r.profileChangedPending) {
    r.profileChangedPending = false;
    auto* e = reinterpret_cast<XrEventDataInteractionProfileChanged*>(buffer);
    *e = {XR_TYPE_EVENT_DATA_INTERACTION_PROFILE_CHANGED, nullptr, sessionHandle()};
    return XR_SUCCESS;
  }
  if (r.pendingStates.empty()) return XR_EVENT_UNAVAILABLE;
  r.state = r.pendingStates.front();
  r.pendingStates.pop_front();
  auto* e = reinterpret_cast<XrEventDataSessionStateChanged*>(buffer);
  *e = {XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED, nullptr, sessionHandle(), r.state,
        kFirstDisplay + r.waitedFrames * kFramePeriod};
  return XR_SUCCESS;
}

XrResult waitFrame(XrSession, const XrFrameWaitInfo*, XrFrameState* state) {
  Runtime& r = runtime();
  if (!r.running) return XR_ERROR_SESSION_NOT_RUNNING;
  const int frame = r.waitedFrames++;
  if (frame == r.script.exitAt) stepDown();
  state->predictedDisplayTime = kFirstDisplay + frame * kFramePeriod;
  state->predictedDisplayPeriod = kFramePeriod;
  state->shouldRender = r.state == XR_SESSION_STATE_VISIBLE || r.state == XR_SESSION_STATE_FOCUSED;
  if (frame == r.script.loseAt && !r.lost) {
    queue(XR_SESSION_STATE_LOSS_PENDING);
    r.lost = true;
    return XR_SESSION_LOSS_PENDING;  // a success code; the next calls fail as lost
  }
  return lostOr(XR_SUCCESS);
}

XrResult beginFrame(XrSession, const XrFrameBeginInfo*) {
  Runtime& r = runtime();
  if (!r.running) return XR_ERROR_SESSION_NOT_RUNNING;
  if (r.frameBegun) return lostOr(XR_FRAME_DISCARDED);
  r.frameBegun = true;
  return lostOr(XR_SUCCESS);
}

// Reads back every view of a projection layer and logs what it says about them.
XrResult takeProjection(const XrCompositionLayerProjection& layer, int frame) {
  if (layer.viewCount != 2) return XR_ERROR_VALIDATION_FAILURE;
  for (uint32_t i = 0; i < layer.viewCount; ++i) {
    const XrCompositionLayerProjectionView& v = layer.views[i];
    Swapchain* colour = findSwapchain(v.subImage.swapchain);
    if (!colour || colour->released < 0) return XR_ERROR_LAYER_INVALID;
    char name[64];
    std::snprintf(name, sizeof name, "frame_%03d_view_%u", frame, i);
    writeImage(*colour, v.subImage.imageArrayIndex, name);
    std::ostringstream line;
    line << frame << " " << i << " pose " << v.pose.position.x << " " << v.pose.position.y << " "
         << v.pose.position.z << " " << v.pose.orientation.x << " " << v.pose.orientation.y << " "
         << v.pose.orientation.z << " " << v.pose.orientation.w << " fov " << v.fov.angleLeft << " "
         << v.fov.angleRight << " " << v.fov.angleUp << " " << v.fov.angleDown;
    for (auto* next = static_cast<const XrBaseInStructure*>(v.next); next; next = next->next) {
      if (next->type != XR_TYPE_COMPOSITION_LAYER_DEPTH_INFO_KHR) continue;
      const auto* depth = reinterpret_cast<const XrCompositionLayerDepthInfoKHR*>(next);
      Swapchain* d = findSwapchain(depth->subImage.swapchain);
      if (!d || d->released < 0) return XR_ERROR_LAYER_INVALID;
      writeImage(*d, depth->subImage.imageArrayIndex, std::string(name) + "_depth");
      line << " depth " << depth->nearZ << " " << depth->farZ;
    }
    logLine("frames.log", line.str());
  }
  return XR_SUCCESS;
}

XrResult endFrame(XrSession, const XrFrameEndInfo* info) {
  Runtime& r = runtime();
  if (!r.running) return XR_ERROR_SESSION_NOT_RUNNING;
  if (!r.frameBegun) return XR_ERROR_CALL_ORDER_INVALID;
  if (!contextCurrent()) return XR_ERROR_GRAPHICS_DEVICE_INVALID;
  r.frameBegun = false;
  // A compositor waits for the submitted images before it shows them; so does this one, so
  // a frame's time includes drawing it (bench_xr).
  glFinish();
  const int frame = frameAt(info->displayTime);
  for (uint32_t i = 0; i < info->layerCount; ++i) {
    if (info->layers[i]->type != XR_TYPE_COMPOSITION_LAYER_PROJECTION) continue;
    const XrResult result = takeProjection(
        *reinterpret_cast<const XrCompositionLayerProjection*>(info->layers[i]), frame);
    if (XR_FAILED(result)) return result;
  }
  if (r.endedFrames++ == 0 && !r.exitRequested) {
    queue(XR_SESSION_STATE_SYNCHRONIZED);
    queue(XR_SESSION_STATE_VISIBLE);
    queue(XR_SESSION_STATE_FOCUSED);
  }
  return lostOr(XR_SUCCESS);
}

// Where a space is in the room (STAGE = LOCAL = the room; VIEW = the head) at `frame`.
ScriptPose spacePose(const Space& s, int frame) {
  const Script& script = runtime().script;
  if (s.kind == Space::Kind::Action) {
    const std::string hand = pathString(s.subaction) == "/user/hand/left" ? "left" : "right";
    const ScriptPose grip = script.pose(hand, frame);
    const ScriptPose offset = fromXr(s.offset);
    return {grip.orientation * offset.orientation,
            grip.orientation * offset.position + grip.position};
  }
  if (s.reference == XR_REFERENCE_SPACE_TYPE_VIEW) return script.pose("head", frame);
  return fromXr(s.offset);
}

ScriptPose relative(const ScriptPose& base, const ScriptPose& p) {
  const Eigen::Quaternionf inv = base.orientation.conjugate();
  return {inv * p.orientation, inv * (p.position - base.position)};
}

XrResult locateViews(XrSession, const XrViewLocateInfo* info, XrViewState* state, uint32_t capacity,
                     uint32_t* count, XrView* views) {
  *count = 2;
  if (capacity == 0) return XR_SUCCESS;
  if (capacity < 2) return XR_ERROR_SIZE_INSUFFICIENT;
  const Script& s = runtime().script;
  const int frame = frameAt(info->displayTime);
  const ScriptPose head = s.pose("head", frame);
  const ScriptPose base = spacePose(*reinterpret_cast<Space*>(info->space), frame);
  for (int i = 0; i < 2; ++i) {
    ScriptPose eye = head;
    eye.position +=
        head.orientation * Eigen::Vector3f((i == 0 ? -0.5f : 0.5f) * s.eyeDistance, 0, 0);
    views[i].pose = toXr(relative(base, eye));
    views[i].fov = s.fov[i];
  }
  state->viewStateFlags = XR_VIEW_STATE_ORIENTATION_VALID_BIT | XR_VIEW_STATE_POSITION_VALID_BIT |
                          XR_VIEW_STATE_ORIENTATION_TRACKED_BIT |
                          XR_VIEW_STATE_POSITION_TRACKED_BIT;
  return lostOr(XR_SUCCESS);
}

XrResult enumerateReferenceSpaces(XrSession, uint32_t capacity, uint32_t* count,
                                  XrReferenceSpaceType* types) {
  const XrReferenceSpaceType offered[] = {
      XR_REFERENCE_SPACE_TYPE_VIEW, XR_REFERENCE_SPACE_TYPE_LOCAL, XR_REFERENCE_SPACE_TYPE_STAGE};
  *count = 3;
  if (capacity == 0) return XR_SUCCESS;
  if (capacity < 3) return XR_ERROR_SIZE_INSUFFICIENT;
  std::memcpy(types, offered, sizeof offered);
  return XR_SUCCESS;
}

XrResult createReferenceSpace(XrSession, const XrReferenceSpaceCreateInfo* info, XrSpace* space) {
  auto s = std::make_unique<Space>();
  s->reference = info->referenceSpaceType;
  s->offset = info->poseInReferenceSpace;
  *space = reinterpret_cast<XrSpace>(s.get());
  runtime().spaces.push_back(std::move(s));
  return XR_SUCCESS;
}

XrResult boundsRect(XrSession, XrReferenceSpaceType, XrExtent2Df* bounds) {
  *bounds = {3.0f, 3.0f};
  return XR_SUCCESS;
}

XrResult destroySpace(XrSpace space) {
  auto& spaces = runtime().spaces;
  for (auto it = spaces.begin(); it != spaces.end(); ++it)
    if (reinterpret_cast<XrSpace>(it->get()) == space) {
      spaces.erase(it);
      return XR_SUCCESS;
    }
  return XR_ERROR_HANDLE_INVALID;
}

XrResult locateSpace(XrSpace space, XrSpace baseSpace, XrTime time, XrSpaceLocation* location) {
  const int frame = frameAt(time);
  const ScriptPose p = relative(spacePose(*reinterpret_cast<Space*>(baseSpace), frame),
                                spacePose(*reinterpret_cast<Space*>(space), frame));
  location->pose = toXr(p);
  location->locationFlags =
      XR_SPACE_LOCATION_ORIENTATION_VALID_BIT | XR_SPACE_LOCATION_POSITION_VALID_BIT |
      XR_SPACE_LOCATION_ORIENTATION_TRACKED_BIT | XR_SPACE_LOCATION_POSITION_TRACKED_BIT;
  return XR_SUCCESS;
}

}  // namespace

void stepDown() {
  switch (lastState()) {
    case XR_SESSION_STATE_FOCUSED:
      queue(XR_SESSION_STATE_VISIBLE);
      [[fallthrough]];
    case XR_SESSION_STATE_VISIBLE:
      queue(XR_SESSION_STATE_SYNCHRONIZED);
      [[fallthrough]];
    case XR_SESSION_STATE_SYNCHRONIZED:
    case XR_SESSION_STATE_READY:
      queue(XR_SESSION_STATE_STOPPING);
      break;
    default:
      break;
  }
}

PFN_xrCreateSession xrCreateSession_impl = createSession;
PFN_xrDestroySession xrDestroySession_impl = destroySession;
PFN_xrBeginSession xrBeginSession_impl = beginSession;
PFN_xrEndSession xrEndSession_impl = endSession;
PFN_xrRequestExitSession xrRequestExitSession_impl = requestExitSession;
PFN_xrPollEvent xrPollEvent_impl = pollEvent;
PFN_xrWaitFrame xrWaitFrame_impl = waitFrame;
PFN_xrBeginFrame xrBeginFrame_impl = beginFrame;
PFN_xrEndFrame xrEndFrame_impl = endFrame;
PFN_xrLocateViews xrLocateViews_impl = locateViews;
PFN_xrEnumerateReferenceSpaces xrEnumerateReferenceSpaces_impl = enumerateReferenceSpaces;
PFN_xrCreateReferenceSpace xrCreateReferenceSpace_impl = createReferenceSpace;
PFN_xrGetReferenceSpaceBoundsRect xrGetReferenceSpaceBoundsRect_impl = boundsRect;
PFN_xrDestroySpace xrDestroySpace_impl = destroySpace;
PFN_xrLocateSpace xrLocateSpace_impl = locateSpace;

}  // namespace tvm::xrtest
