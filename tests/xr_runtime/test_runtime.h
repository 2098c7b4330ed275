#pragma once
// The test runtime's state and its entry points, shared by the files that implement them.
// One instance, one system (an HMD with two views), one session at a time; single-threaded,
// as the presenter calls it. Handles are pointers to these objects.
// Eigen before Xlib: X.h defines Success, which Eigen's headers refuse.
#include "runtime_script.h"
#define XR_USE_PLATFORM_XLIB
#define XR_USE_GRAPHICS_API_OPENGL
#include <GL/glx.h>
#include <openxr/openxr.h>
#include <openxr/openxr_platform.h>

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace tvm::xrtest {

struct Swapchain {
  std::vector<GLuint> images;
  int64_t format = 0;
  uint32_t width = 0, height = 0;
  XrSwapchainUsageFlags usage = 0;
  int acquired = -1, waited = -1, released = -1;  // image indices
  uint32_t next = 0;
};

struct Action {
  std::string name;
  XrActionType type = XR_ACTION_TYPE_FLOAT_INPUT;
  std::vector<XrPath> subactions;
};

struct Space {
  enum class Kind { Reference, Action } kind = Kind::Reference;
  XrReferenceSpaceType reference = XR_REFERENCE_SPACE_TYPE_STAGE;
  Action* action = nullptr;
  XrPath subaction = XR_NULL_PATH;
  XrPosef offset{};
};

struct Runtime {
  Script script;
  std::string outputDir;           // TVM_XR_TEST_OUTPUT: eye images and the frame log
  std::vector<std::string> paths;  // XrPath p is paths[p - 1]
  std::map<XrPath, std::vector<XrActionSuggestedBinding>> suggested;  // per profile
  std::vector<std::unique_ptr<Action>> actions;
  std::vector<std::unique_ptr<Space>> spaces;
  std::vector<std::unique_ptr<Swapchain>> swapchains;
  bool instance = false, session = false, attached = false, graphicsRequirementsAsked = false;
  XrGraphicsBindingOpenGLXlibKHR binding{};
  XrSessionState state = XR_SESSION_STATE_UNKNOWN;
  std::deque<XrSessionState> pendingStates;
  bool profileChangedPending = false;
  bool running = false, exitRequested = false, lost = false, frameBegun = false;
  int waitedFrames = 0;  // xrWaitFrame calls so far
  int endedFrames = 0;
  int syncedFrame = 0;  // the frame xrSyncActions sampled
  std::map<std::pair<Action*, XrPath>, Eigen::Vector2f> lastSynced;  // for changedSinceLastSync
  std::map<std::pair<Action*, XrPath>, bool> changed;
};

Runtime& runtime();
XrPath internPath(const std::string& path);
const std::string& pathString(XrPath path);  // "" for XR_NULL_PATH or an unknown path
// The frame a time belongs to (frame n is displayed at kFirstDisplay + n · kFramePeriod).
constexpr XrTime kFirstDisplay = 1'000'000'000;
constexpr XrDuration kFramePeriod = 11'111'111;
int frameAt(XrTime time);
XrPosef toXr(const ScriptPose& pose);
ScriptPose fromXr(const XrPosef& pose);
// Is the session's GL context current? (the runtime only touches GL then)
bool contextCurrent();
// Appends a line to TVM_XR_TEST_OUTPUT/<file>.
void logLine(const std::string& file, const std::string& line);
// Queue the step down from where the session is to STOPPING (exit asked by either side).
void stepDown();

// Entry points, by group (each file defines its own and lists them here for the dispatch).
// (clang-format does not settle on these lists)
// clang-format off
#define TVM_XR_SESSION_FUNCTIONS(X) \
  X(xrCreateSession) X(xrDestroySession) X(xrBeginSession) X(xrEndSession) \
  X(xrRequestExitSession) X(xrPollEvent) X(xrWaitFrame) X(xrBeginFrame) X(xrEndFrame) \
  X(xrLocateViews) X(xrEnumerateReferenceSpaces) X(xrCreateReferenceSpace) \
  X(xrGetReferenceSpaceBoundsRect) X(xrDestroySpace) X(xrLocateSpace)
#define TVM_XR_SWAPCHAIN_FUNCTIONS(X) \
  X(xrEnumerateSwapchainFormats) X(xrCreateSwapchain) X(xrDestroySwapchain) \
  X(xrEnumerateSwapchainImages) X(xrAcquireSwapchainImage) X(xrWaitSwapchainImage) \
  X(xrReleaseSwapchainImage)
#define TVM_XR_INPUT_FUNCTIONS(X) \
  X(xrStringToPath) X(xrPathToString) X(xrCreateActionSet) X(xrDestroyActionSet) \
  X(xrCreateAction) X(xrDestroyAction) X(xrSuggestInteractionProfileBindings) \
  X(xrAttachSessionActionSets) X(xrGetCurrentInteractionProfile) X(xrSyncActions) \
  X(xrGetActionStateBoolean) X(xrGetActionStateFloat) X(xrGetActionStateVector2f) \
  X(xrGetActionStatePose) X(xrCreateActionSpace) X(xrApplyHapticFeedback) \
  X(xrStopHapticFeedback) X(xrEnumerateBoundSourcesForAction) X(xrGetInputSourceLocalizedName)
// clang-format on

#define TVM_XR_DECLARE(name) extern PFN_##name name##_impl;
TVM_XR_SESSION_FUNCTIONS(TVM_XR_DECLARE)
TVM_XR_SWAPCHAIN_FUNCTIONS(TVM_XR_DECLARE)
TVM_XR_INPUT_FUNCTIONS(TVM_XR_DECLARE)
#undef TVM_XR_DECLARE

// Reads back the image `index` of a swapchain into TVM_XR_TEST_OUTPUT/<name>.ppm (colour) or
// .pgm (depth, 16-bit); the GL context must be current.
void writeImage(const Swapchain& swapchain, uint32_t imageArrayIndex, const std::string& name);
Swapchain* findSwapchain(XrSwapchain handle);

}  // namespace tvm::xrtest
