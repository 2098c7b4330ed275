// View > VR scale: the choice and the fitted height are remembered (a bad height is refused,
// the command line's choice is not remembered), and in the real window through the test
// runtime the scene's bounding box stands as tall in the room as chosen — a fitted height,
// then true size when the menu's action is triggered mid-session, on the floor each time.
#include <gtest/gtest.h>

#include <vtkRenderer.h>
#include <QAction>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>
#include <QSignalSpy>
#include <QTest>
#include <limits>

#include "app/gui/edit_autosave.h"
#include "app/gui/edit_controller.h"
#include "app/gui/main_window.h"
#include "app/gui/vr_mode.h"
#include "app/gui/vr_scale_menu.h"
#include "support/test_paths.h"
#include "widgets/sample_sequence.h"
#include "widgets/vtk_viewport.h"
#include "widgets/xr/xr_presenter.h"
#include "widgets/xr/xr_test_environment.h"

namespace tvm {
namespace {

const QString kGroup = QStringLiteral("vr");

QAction* actionNamed(QMenu* menu, const QString& prefix) {
  for (QAction* action : menu->actions())
    if (action->text().remove(QLatin1Char('&')).startsWith(prefix)) return action;
  return nullptr;
}

TEST(VrScaleMenu, AChoiceIsRememberedAndABadHeightIsRefused) {
  QSettings().remove(kGroup);
  {
    VrScaleMenu menu;
    EXPECT_EQ(menu.settings().size, SceneSize::Auto);
    EXPECT_EQ(menu.settings().fitHeight, 1.7);
    EXPECT_TRUE(actionNamed(menu.menu(), QStringLiteral("Automatic"))->isChecked());
    QSignalSpy changed(&menu, &VrScaleMenu::changed);
    EXPECT_TRUE(menu.setFitHeight(1.25));
    EXPECT_EQ(changed.count(), 1);
    EXPECT_FALSE(menu.setFitHeight(0));
    EXPECT_FALSE(menu.setFitHeight(-2));
    EXPECT_FALSE(menu.setFitHeight(std::numeric_limits<double>::quiet_NaN()));
    EXPECT_FALSE(menu.setFitHeight(std::numeric_limits<double>::infinity()));
    EXPECT_EQ(changed.count(), 1);
    EXPECT_EQ(menu.settings().fitHeight, 1.25);
  }
  {
    VrScaleMenu again;
    EXPECT_EQ(again.settings().size, SceneSize::FitHeight);
    EXPECT_EQ(again.settings().fitHeight, 1.25);
    QAction* fitted = actionNamed(again.menu(), QStringLiteral("Fitted to 1.25 m"));
    ASSERT_NE(fitted, nullptr);
    EXPECT_TRUE(fitted->isChecked());
    again.setSceneSize(SceneSize::TrueSize);
  }
  {
    VrScaleMenu third;
    EXPECT_EQ(third.settings().size, SceneSize::TrueSize);
    EXPECT_EQ(third.settings().fitHeight, 1.25);  // kept for the next fitted choice
    third.override(*VrScaleMenu::parse(QStringLiteral("0.5")));
    EXPECT_EQ(third.settings().size, SceneSize::FitHeight);
    EXPECT_TRUE(actionNamed(third.menu(), QStringLiteral("Fitted to 0.5 m"))->isChecked());
  }
  EXPECT_EQ(VrScaleMenu().settings().size, SceneSize::TrueSize);  // the override was one run's
  QSettings().remove(kGroup);
}

TEST(VrScaleMenu, ReadsTheCommandLinesWords) {
  EXPECT_EQ(VrScaleMenu::parse(QStringLiteral("auto"))->size, SceneSize::Auto);
  EXPECT_EQ(VrScaleMenu::parse(QStringLiteral("true"))->size, SceneSize::TrueSize);
  const auto fitted = VrScaleMenu::parse(QStringLiteral("0.9"));
  ASSERT_TRUE(fitted);
  EXPECT_EQ(fitted->size, SceneSize::FitHeight);
  EXPECT_EQ(fitted->fitHeight, 0.9);
  for (const char* bad : {"", "metres", "0", "-1", "inf", "nan", "1.7m"})
    EXPECT_FALSE(VrScaleMenu::parse(QString::fromLatin1(bad))) << bad;
}

class VrScaleTest : public ::testing::Test {
 protected:
  void SetUp() override {
    QSettings().remove(kGroup);
    test::SphereSequenceOptions options;
    options.frames = 2;
    options.centers = 8;
    folder_ = scratch_ / "spheres";
    test::writeSequenceFolder(test::makeSphereSequence(options), folder_);
    window_.setUnsavedChangesHook([] { return MainWindow::UnsavedAnswer::Discard; });
    window_.findChild<EditAutosave*>("autosave")->setRecoveryHook([](const QString&, int) {
      return false;
    });
    window_.resize(640, 480);
    window_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window_));
    ASSERT_TRUE(window_.openFolder(path(folder_)));
    ASSERT_TRUE(window_.waitUntilReady());
  }
  void TearDown() override {
    QSettings().remove(kGroup);
    removeAutosave(path(folder_));
    removeMask(path(folder_));
  }
  static QString path(const std::filesystem::path& p) { return QString::fromStdString(p.string()); }
  QMenu* scaleMenu() {
    for (QAction* menu : window_.menuBar()->actions())
      if (menu->menu() && menu->text() == QStringLiteral("&View"))
        if (QAction* scale = actionNamed(menu->menu(), QStringLiteral("VR scale")))
          return scale->menu();
    return nullptr;
  }
  // Waits for `more` XR frames rendered from now.
  static bool renderMore(XrPresenter& presenter, int more) {
    const int target = presenter.framesRendered() + more;
    return QTest::qWaitFor([&] { return presenter.framesRendered() >= target; }, 20000);
  }

  test::ScratchDir scratch_;
  std::filesystem::path folder_;
  MainWindow window_;
};

TEST_F(VrScaleTest, TheSceneStandsAsTallAsChosenOnTheFloorAndAChangePlacesItAgain) {
  test::XrTestEnvironment environment("pose head 0 0 1.6 0 0 0 0 1\n");
  VrMode vr(window_);
  QMenu* menu = scaleMenu();
  ASSERT_NE(menu, nullptr) << "no View > VR scale";
  double b[6];
  window_.viewport()->renderer()->ComputeVisiblePropBounds(b);
  const double height = b[3] - b[2];
  ASSERT_GT(height, 0);
  const Eigen::Vector3d sole((b[0] + b[1]) / 2, b[2], (b[4] + b[5]) / 2);

  ASSERT_TRUE(vr.scale().setFitHeight(0.8));
  ASSERT_TRUE(vr.setOn(true)) << vr.presenter().message().toStdString();
  ASSERT_TRUE(renderMore(vr.presenter(), 3));
  const Similarity fitted = vr.presenter().sceneToRoom();
  EXPECT_NEAR(fitted.scale * height, 0.8, 1e-9);
  EXPECT_NEAR(fitted.apply(sole).y(), 0, 1e-9);  // on the STAGE floor

  QAction* trueSize = actionNamed(menu, QStringLiteral("True size"));
  ASSERT_NE(trueSize, nullptr);
  trueSize->trigger();
  ASSERT_TRUE(renderMore(vr.presenter(), 3));
  const Similarity real = vr.presenter().sceneToRoom();
  EXPECT_EQ(real.scale, 1.0);
  EXPECT_NEAR(real.apply(sole).y(), 0, 1e-9);
  EXPECT_EQ(QSettings().value(QStringLiteral("vr/sceneSize")).toString(), QStringLiteral("true"));

  vr.setOn(false);
  ASSERT_TRUE(QTest::qWaitFor([&] { return !vr.presenter().isActive(); }, 10000));
  EXPECT_EQ(environment.validationReport(), "");
}

}  // namespace
}  // namespace tvm
