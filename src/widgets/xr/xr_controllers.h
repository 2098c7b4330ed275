#pragma once
// The controllers through OpenXR actions: one action set with grip and aim poses, trigger,
// squeeze, thumbstick, two buttons, the thumbstick's click and a haptic output per hand,
// and suggested bindings for khr/simple_controller, oculus/touch_controller,
// valve/index_controller and htc/vive_controller (README: the controller map). Each frame,
// sync() reads them all into an XrInput in the given space.
#include <openxr/openxr.h>

#include "widgets/xr/xr_input.h"

namespace tvm {

class XrConnection;

class XrControllers {
 public:
  XrControllers(const XrConnection& connection, XrSession session);  // throws XrError
  ~XrControllers();
  XrControllers(const XrControllers&) = delete;
  XrControllers& operator=(const XrControllers&) = delete;

  // xrSyncActions and every state, poses located in `space` at `time`. Returns false (and
  // leaves `input` untracked) without input focus. Throws XrError (e.g. session lost).
  bool sync(XrSpace space, XrTime time, XrInput& input);
  void pulse(Hand hand, float amplitude, double seconds);

 private:
  XrAction createAction(const char* name, const char* localized, XrActionType type);
  void suggest(const char* profile, const std::vector<std::pair<XrAction, const char*>>& bindings);
  void suggestBindings();
  XrPath path(const char* text) const;

  XrInstance instance_;
  XrSession session_;
  XrActionSet set_ = XR_NULL_HANDLE;
  XrPath hands_[2] = {XR_NULL_PATH, XR_NULL_PATH};
  XrAction grip_ = XR_NULL_HANDLE, aim_ = XR_NULL_HANDLE, trigger_ = XR_NULL_HANDLE,
           squeeze_ = XR_NULL_HANDLE, thumbstick_ = XR_NULL_HANDLE, primary_ = XR_NULL_HANDLE,
           secondary_ = XR_NULL_HANDLE, recentre_ = XR_NULL_HANDLE, haptic_ = XR_NULL_HANDLE;
  XrSpace gripSpace_[2] = {XR_NULL_HANDLE, XR_NULL_HANDLE};
  XrSpace aimSpace_[2] = {XR_NULL_HANDLE, XR_NULL_HANDLE};
};

}  // namespace tvm
