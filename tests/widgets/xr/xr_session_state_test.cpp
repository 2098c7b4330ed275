// The session lifecycle driven through every XrSessionState transition.
#include <gtest/gtest.h>

#include <vector>

#include "widgets/xr/xr_session_state.h"

namespace tvm {
namespace {

struct Step {
  XrSessionState state;
  XrCommand command;
  bool running, visible, focused, over;
};

void drive(XrSessionLifecycle& life, const std::vector<Step>& steps) {
  for (const Step& s : steps) {
    SCOPED_TRACE(std::string(sessionStateName(s.state)));
    EXPECT_EQ(life.onStateChanged(s.state), s.command);
    EXPECT_EQ(life.state(), s.state);
    EXPECT_EQ(life.isRunning(), s.running);
    EXPECT_EQ(life.isVisible(), s.visible);
    EXPECT_EQ(life.hasInputFocus(), s.focused);
    EXPECT_EQ(life.isOver(), s.over);
    EXPECT_EQ(life.warning(), "");
  }
}

constexpr auto None = XrCommand::None;

TEST(XrSessionLifecycle, AWholeSessionUpAndDownAndOut) {
  XrSessionLifecycle life;
  EXPECT_FALSE(life.isRunning());
  drive(life, {{XR_SESSION_STATE_IDLE, None, false, false, false, false},
               {XR_SESSION_STATE_READY, XrCommand::BeginSession, true, false, false, false},
               {XR_SESSION_STATE_SYNCHRONIZED, None, true, false, false, false},
               {XR_SESSION_STATE_VISIBLE, None, true, true, false, false},
               {XR_SESSION_STATE_FOCUSED, None, true, true, true, false},
               {XR_SESSION_STATE_VISIBLE, None, true, true, false, false},  // e.g. a system menu
               {XR_SESSION_STATE_FOCUSED, None, true, true, true, false},
               {XR_SESSION_STATE_VISIBLE, None, true, true, false, false},
               {XR_SESSION_STATE_SYNCHRONIZED, None, true, false, false, false},  // headset off
               {XR_SESSION_STATE_VISIBLE, None, true, true, false, false},
               {XR_SESSION_STATE_SYNCHRONIZED, None, true, false, false, false},
               {XR_SESSION_STATE_STOPPING, XrCommand::EndSession, false, false, false, false},
               {XR_SESSION_STATE_IDLE, None, false, false, false, false},
               // A session may run again after stopping.
               {XR_SESSION_STATE_READY, XrCommand::BeginSession, true, false, false, false},
               {XR_SESSION_STATE_SYNCHRONIZED, None, true, false, false, false},
               {XR_SESSION_STATE_STOPPING, XrCommand::EndSession, false, false, false, false},
               {XR_SESSION_STATE_IDLE, None, false, false, false, false},
               {XR_SESSION_STATE_EXITING, XrCommand::DestroySession, false, false, false, true}});
}

TEST(XrSessionLifecycle, LossPendingFromEveryStateDestroysTheSession) {
  const std::vector<XrSessionState> path = {XR_SESSION_STATE_IDLE, XR_SESSION_STATE_READY,
                                            XR_SESSION_STATE_SYNCHRONIZED, XR_SESSION_STATE_VISIBLE,
                                            XR_SESSION_STATE_FOCUSED};
  for (size_t stop = 0; stop <= path.size(); ++stop) {
    XrSessionLifecycle life;
    for (size_t i = 0; i < stop; ++i)
      life.onStateChanged(path[i]);
    SCOPED_TRACE(std::string(sessionStateName(life.state())));
    EXPECT_EQ(life.onStateChanged(XR_SESSION_STATE_LOSS_PENDING), XrCommand::DestroySession);
    EXPECT_EQ(life.warning(), "");
    EXPECT_TRUE(life.isOver());
    EXPECT_TRUE(life.wasLost());
    EXPECT_FALSE(life.isRunning());
    EXPECT_FALSE(life.isVisible());
    // Nothing more to do once over, whatever the runtime says next.
    EXPECT_EQ(life.onStateChanged(XR_SESSION_STATE_READY), None);
  }
}

TEST(XrSessionLifecycle, EveryPairOfStatesIsClassified) {
  // The specification's lifecycle, written out as its diagram has it.
  const XrSessionState all[] = {
      XR_SESSION_STATE_UNKNOWN,      XR_SESSION_STATE_IDLE,         XR_SESSION_STATE_READY,
      XR_SESSION_STATE_SYNCHRONIZED, XR_SESSION_STATE_VISIBLE,      XR_SESSION_STATE_FOCUSED,
      XR_SESSION_STATE_STOPPING,     XR_SESSION_STATE_LOSS_PENDING, XR_SESSION_STATE_EXITING};
  const std::vector<std::pair<XrSessionState, XrSessionState>> edges = {
      {XR_SESSION_STATE_UNKNOWN, XR_SESSION_STATE_IDLE},
      {XR_SESSION_STATE_IDLE, XR_SESSION_STATE_READY},
      {XR_SESSION_STATE_IDLE, XR_SESSION_STATE_EXITING},
      {XR_SESSION_STATE_READY, XR_SESSION_STATE_SYNCHRONIZED},
      {XR_SESSION_STATE_SYNCHRONIZED, XR_SESSION_STATE_VISIBLE},
      {XR_SESSION_STATE_SYNCHRONIZED, XR_SESSION_STATE_STOPPING},
      {XR_SESSION_STATE_VISIBLE, XR_SESSION_STATE_FOCUSED},
      {XR_SESSION_STATE_VISIBLE, XR_SESSION_STATE_SYNCHRONIZED},
      {XR_SESSION_STATE_FOCUSED, XR_SESSION_STATE_VISIBLE},
      {XR_SESSION_STATE_STOPPING, XR_SESSION_STATE_IDLE}};
  int expected = 0;
  for (XrSessionState from : all)
    for (XrSessionState to : all) {
      bool edge = to == XR_SESSION_STATE_LOSS_PENDING && from != XR_SESSION_STATE_EXITING;
      for (const auto& e : edges)
        edge = edge || (e.first == from && e.second == to);
      expected += edge;
      EXPECT_EQ(XrSessionLifecycle::isExpected(from, to), edge)
          << sessionStateName(from) << " → " << sessionStateName(to);
    }
  EXPECT_EQ(expected, 10 + 8);
}

TEST(XrSessionLifecycle, AnUnexpectedTransitionIsFollowedAndNamed) {
  XrSessionLifecycle life;
  life.onStateChanged(XR_SESSION_STATE_IDLE);
  life.onStateChanged(XR_SESSION_STATE_READY);
  life.onStateChanged(XR_SESSION_STATE_SYNCHRONIZED);
  life.onStateChanged(XR_SESSION_STATE_VISIBLE);
  // Straight to STOPPING, skipping SYNCHRONIZED: still end the session.
  EXPECT_EQ(life.onStateChanged(XR_SESSION_STATE_STOPPING), XrCommand::EndSession);
  EXPECT_EQ(life.warning(), "VISIBLE → STOPPING");
  EXPECT_FALSE(life.isRunning());
}

TEST(XrSessionLifecycle, ExitRequests) {
  XrSessionLifecycle before;
  before.onStateChanged(XR_SESSION_STATE_IDLE);
  EXPECT_FALSE(before.requestExit());  // never began: destroy at once
  XrSessionLifecycle running;
  running.onStateChanged(XR_SESSION_STATE_IDLE);
  running.onStateChanged(XR_SESSION_STATE_READY);
  EXPECT_TRUE(running.requestExit());  // xrRequestExitSession, then the runtime steps down
  EXPECT_TRUE(running.exitRequested());
}

}  // namespace
}  // namespace tvm
