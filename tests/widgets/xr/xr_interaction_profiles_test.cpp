// Every interaction profile the presenter suggests bindings for, driven through the real
// loader by the test runtime playing it (under the core validation layer): each scripted
// source arrives in the XrInput field the grab reads — Touch and Index by their trigger,
// squeeze, thumbstick, A, B and stick click; the Vive wand by its trackpad (and its click)
// and menu button; the simple controller by select and menu — and a source the profile
// does not have (a Vive's thumbstick) arrives nowhere.
#include <gtest/gtest.h>

#include <QTest>
#include <fstream>
#include <sstream>

#include "widgets/vtk_viewport.h"
#include "widgets/xr/xr_presenter.h"
#include "widgets/xr/xr_test_environment.h"

namespace tvm {
namespace {

struct Profile {
  const char* name;     // after /interaction_profiles/
  const char* squeeze;  // the script's source names for this controller
  const char* stick;
  const char* primary;
  const char* secondary;  // null: the controller has none
  float squeezed;         // what the squeeze source reads (a click is 1)
};

void PrintTo(const Profile& p, std::ostream* out) {
  *out << p.name;
}

// What the right hand's fields reached over the session.
struct Seen {
  float trigger = 0, squeeze = 0;
  Eigen::Vector2f stick = Eigen::Vector2f::Zero();
  bool primary = false, secondary = false, stickClick = false, tracked = false;
  void add(const XrHandState& h) {
    tracked = tracked || h.tracked;
    trigger = std::max(trigger, h.trigger);
    squeeze = std::max(squeeze, h.squeeze);
    if (h.thumbstick.norm() > stick.norm()) stick = h.thumbstick;
    primary = primary || h.primary;
    secondary = secondary || h.secondary;
    stickClick = stickClick || h.stickClick;
  }
};

std::string scriptFor(const Profile& p, bool simple) {
  std::ostringstream s;
  s << "profile " << p.name << "\n";
  s << "pose head 0 0 1.6 0 0 0 0 1\npose right 0 0.2 1.3 -0.4 0 0 0 1\n";
  if (simple) {
    s << "input right/select 10 1\ninput right/select 14 0\n";
  } else {
    s << "input right/trigger 10 0.75\ninput right/trigger 14 0\n";
    s << "input right/" << p.squeeze << " 20 " << p.squeezed << "\ninput right/" << p.squeeze
      << " 24 0\n";
    s << "input right/" << p.stick << " 30 0.5 -0.25\ninput right/" << p.stick << " 34 0 0\n";
    s << "input right/" << p.stick << "/click 60 1\ninput right/" << p.stick << "/click 64 0\n";
    if (std::string(p.stick) != "thumbstick")  // a source this controller does not have
      s << "input right/thumbstick 70 -0.9 0.9\n";
  }
  s << "input right/" << p.primary << " 40 1\ninput right/" << p.primary << " 44 0\n";
  if (p.secondary)
    s << "input right/" << p.secondary << " 50 1\ninput right/" << p.secondary << " 54 0\n";
  s << "exit 80\n";
  return s.str();
}

class XrInteractionProfiles : public ::testing::TestWithParam<Profile> {};

TEST_P(XrInteractionProfiles, EachSourceReachesItsField) {
  const Profile& p = GetParam();
  const bool simple = std::string(p.name) == "khr/simple_controller";
  test::XrTestEnvironment environment(scriptFor(p, simple));
  VtkViewport viewport;
  viewport.resize(160, 120);
  viewport.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&viewport));
  XrPresenter presenter(&viewport);
  Seen seen;
  presenter.setInputHandler([&](const XrInput& input) { seen.add(input.hand(Hand::Right)); });
  ASSERT_TRUE(presenter.start()) << presenter.message().toStdString();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !presenter.isActive(); }, 60000));
  EXPECT_EQ(environment.validationReport(), "");

  std::ifstream log((environment.output() + "/profile.log").toStdString());
  std::string played;
  std::getline(log, played);
  EXPECT_EQ(played, std::string("/interaction_profiles/") + p.name);  // the runtime played it

  EXPECT_TRUE(seen.tracked);
  EXPECT_EQ(seen.trigger, simple ? 1.0f : 0.75f);
  EXPECT_TRUE(seen.primary);
  EXPECT_EQ(seen.secondary, p.secondary != nullptr);
  if (simple) {
    EXPECT_EQ(seen.squeeze, 0);
    EXPECT_EQ(seen.stick, Eigen::Vector2f::Zero());
    EXPECT_FALSE(seen.stickClick);
    return;
  }
  EXPECT_EQ(seen.squeeze, p.squeezed);
  EXPECT_EQ(seen.stick, Eigen::Vector2f(0.5f, -0.25f));  // never the Vive's decoy thumbstick
  EXPECT_TRUE(seen.stickClick);
}

INSTANTIATE_TEST_SUITE_P(
    Controllers, XrInteractionProfiles,
    ::testing::Values(Profile{"oculus/touch_controller", "squeeze", "thumbstick", "a", "b", 0.6f},
                      Profile{"valve/index_controller", "squeeze", "thumbstick", "a", "b", 0.6f},
                      Profile{"htc/vive_controller", "squeeze", "trackpad", "menu", nullptr, 1},
                      Profile{"khr/simple_controller", "", "", "menu", nullptr, 0}),
    [](const ::testing::TestParamInfo<Profile>& info) {
      std::string name = info.param.name;
      name = name.substr(name.find('/') + 1);
      name.erase(name.find('_'), 1);
      return name;
    });

}  // namespace
}  // namespace tvm
