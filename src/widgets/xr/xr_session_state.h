#pragma once
// The OpenXR session lifecycle as a small state machine (no OpenXR calls, so every
// transition can be tested): the runtime reports a new XrSessionState, this says what the
// application must do about it (begin, end or destroy the session) and whether frames are to
// be waited for, rendered and given input. Transitions the specification's lifecycle does
// not have are followed — the runtime is the authority — but named in warning().
#include <openxr/openxr.h>

#include <string>
#include <string_view>

namespace tvm {

enum class XrCommand {
  None,
  BeginSession,   // READY: xrBeginSession, then start the frame loop
  EndSession,     // STOPPING: xrEndSession
  DestroySession  // EXITING or LOSS_PENDING: end (when running) and destroy; back to desktop
};

class XrSessionLifecycle {
 public:
  XrSessionState state() const { return state_; }
  // Feeds XrEventDataSessionStateChanged's state; returns the call to make now.
  XrCommand onStateChanged(XrSessionState next);
  // The user leaves VR mode: true when xrRequestExitSession is to be called (the runtime
  // then steps down to STOPPING); false when the session never began and can go at once.
  bool requestExit();
  bool exitRequested() const { return exitRequested_; }

  // Between xrBeginSession and xrEndSession: xrWaitFrame/xrBeginFrame/xrEndFrame every frame.
  bool isRunning() const { return running_; }
  // VISIBLE or FOCUSED: the frame's layers are shown, so render them.
  bool isVisible() const;
  // FOCUSED: controller input reaches this application.
  bool hasInputFocus() const { return state_ == XR_SESSION_STATE_FOCUSED; }
  // EXITING or LOSS_PENDING seen: the session is over.
  bool isOver() const { return over_; }
  bool wasLost() const { return state_ == XR_SESSION_STATE_LOSS_PENDING; }
  // The last transition the lifecycle does not have ("FOCUSED → READY"), or empty.
  const std::string& warning() const { return warning_; }

  // Whether `from` → `to` is a transition of the specification's lifecycle.
  static bool isExpected(XrSessionState from, XrSessionState to);

 private:
  XrSessionState state_ = XR_SESSION_STATE_UNKNOWN;
  bool running_ = false;
  bool over_ = false;
  bool exitRequested_ = false;
  std::string warning_;
};

// "IDLE", "READY", … (the enumerant without its prefix).
std::string_view sessionStateName(XrSessionState state);

}  // namespace tvm
