#include "widgets/xr/xr_session_state.h"

namespace tvm {

std::string_view sessionStateName(XrSessionState state) {
  switch (state) {
    case XR_SESSION_STATE_UNKNOWN:
      return "UNKNOWN";
    case XR_SESSION_STATE_IDLE:
      return "IDLE";
    case XR_SESSION_STATE_READY:
      return "READY";
    case XR_SESSION_STATE_SYNCHRONIZED:
      return "SYNCHRONIZED";
    case XR_SESSION_STATE_VISIBLE:
      return "VISIBLE";
    case XR_SESSION_STATE_FOCUSED:
      return "FOCUSED";
    case XR_SESSION_STATE_STOPPING:
      return "STOPPING";
    case XR_SESSION_STATE_LOSS_PENDING:
      return "LOSS_PENDING";
    case XR_SESSION_STATE_EXITING:
      return "EXITING";
    default:
      return "INVALID";
  }
}

bool XrSessionLifecycle::isExpected(XrSessionState from, XrSessionState to) {
  if (to == XR_SESSION_STATE_LOSS_PENDING) return from != XR_SESSION_STATE_EXITING;
  switch (from) {
    case XR_SESSION_STATE_UNKNOWN:
      return to == XR_SESSION_STATE_IDLE;
    case XR_SESSION_STATE_IDLE:
      return to == XR_SESSION_STATE_READY || to == XR_SESSION_STATE_EXITING;
    case XR_SESSION_STATE_READY:
      return to == XR_SESSION_STATE_SYNCHRONIZED;
    case XR_SESSION_STATE_SYNCHRONIZED:
      return to == XR_SESSION_STATE_VISIBLE || to == XR_SESSION_STATE_STOPPING;
    case XR_SESSION_STATE_VISIBLE:
      return to == XR_SESSION_STATE_FOCUSED || to == XR_SESSION_STATE_SYNCHRONIZED;
    case XR_SESSION_STATE_FOCUSED:
      return to == XR_SESSION_STATE_VISIBLE;
    case XR_SESSION_STATE_STOPPING:
      return to == XR_SESSION_STATE_IDLE;
    default:
      return false;
  }
}

bool XrSessionLifecycle::isVisible() const {
  return state_ == XR_SESSION_STATE_VISIBLE || state_ == XR_SESSION_STATE_FOCUSED;
}

XrCommand XrSessionLifecycle::onStateChanged(XrSessionState next) {
  warning_.clear();
  if (!isExpected(state_, next))
    warning_ = std::string(sessionStateName(state_)) + " → " + std::string(sessionStateName(next));
  state_ = next;
  switch (next) {
    case XR_SESSION_STATE_READY:
      if (running_ || over_) return XrCommand::None;
      running_ = true;
      return XrCommand::BeginSession;
    case XR_SESSION_STATE_STOPPING:
      if (!running_) return XrCommand::None;
      running_ = false;
      return XrCommand::EndSession;
    case XR_SESSION_STATE_EXITING:
    case XR_SESSION_STATE_LOSS_PENDING:
      if (over_) return XrCommand::None;
      over_ = true;
      running_ = false;
      return XrCommand::DestroySession;
    default:
      return XrCommand::None;
  }
}

bool XrSessionLifecycle::requestExit() {
  exitRequested_ = true;
  return running_;
}

}  // namespace tvm
