// A tablet pen edits like the mouse, its pressure scaling the stroke: tablet events with
// pressure 0.4 sent to the viewport drag a center whose committed stroke has 0.4 × the
// strength, and the effector moves 0.4 × as far as under the same mouse drag (its own
// weight is the strength); with the radius chosen, the radius is scaled instead. After the
// stroke the brush dock and the controller hold the user's settings again.
#include <gtest/gtest.h>

#include <vtkCamera.h>
#include <vtkRenderer.h>
#include <QApplication>
#include <QDoubleSpinBox>
#include <QMouseEvent>
#include <QPointingDevice>
#include <QSettings>
#include <QSignalSpy>
#include <QTabletEvent>
#include <QTest>

#include "app/gui/edit_controller.h"
#include "app/gui/edit_input.h"
#include "app/gui/main_window.h"
#include "support/test_paths.h"
#include "widgets/brush_panel.h"
#include "widgets/mask_panel.h"
#include "widgets/sample_sequence.h"
#include "widgets/view_plane_drag.h"
#include "widgets/vtk_viewport.h"

namespace tvm {
namespace {

class TabletTest : public ::testing::Test {
 protected:
  void SetUp() override {
    window_.setErrorReporter(
        [this](const QString&, const QString& message) { errors_ << message; });
    window_.setUnsavedChangesHook([] { return MainWindow::UnsavedAnswer::Discard; });
    window_.resize(1000, 700);
    window_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window_));
    sequence_ = test::makeSphereSequence({});
    test::writeSequenceFolder(sequence_, scratch_ / "spheres");
    QSignalSpy loaded(&window_, &MainWindow::sequenceLoaded);
    ASSERT_TRUE(window_.openFolder(QString::fromStdString((scratch_ / "spheres").string())));
    ASSERT_TRUE(loaded.wait(20000)) << errors_.join("; ").toStdString();
    // The editing session may be prepared on the worker after the load.
    QTRY_VERIFY_WITH_TIMEOUT(edit().hasSession(), 20000);
    window_.model().setMeshOpacity(0.3);
    viewport().grabViewport();  // the camera's aspect is the one of the last render
  }
  void TearDown() override { QSettings().remove(QStringLiteral("tablet")); }

  EditController& edit() { return window_.editController(); }
  VtkViewport& viewport() { return *window_.viewport(); }

  // The center nearest the camera and where it is on screen (widget coordinates, y down).
  int frontCenter() {
    double eye[3];
    viewport().renderer()->GetActiveCamera()->GetPosition(eye);
    const Points& centers = *window_.model().frame()->centers;
    Eigen::Index best = 0;
    (centers.rowwise() - Eigen::RowVector3f(static_cast<float>(eye[0]), static_cast<float>(eye[1]),
                                            static_cast<float>(eye[2])))
        .rowwise()
        .squaredNorm()
        .minCoeff(&best);
    return static_cast<int>(best);
  }
  QPointF screenPosition(int k) {
    const Eigen::Vector3d display = worldToDisplay(
        viewport().renderer(), window_.model().frame()->centers->row(k).transpose().cast<double>());
    return {display.x(), viewport().height() - 1 - display.y()};
  }

  void sendTablet(QEvent::Type type, QPointF at, double pressure) {
    const Qt::MouseButton button = type == QEvent::TabletMove ? Qt::NoButton : Qt::LeftButton;
    const Qt::MouseButtons buttons = type == QEvent::TabletRelease ? Qt::NoButton : Qt::LeftButton;
    QTabletEvent event(type, &pen_, at, viewport().mapToGlobal(at), pressure, 0.0f, 0.0f, 0.0f, 0.0,
                       0.0f, Qt::NoModifier, button, buttons);
    QApplication::sendEvent(&viewport(), &event);
  }
  void sendMouse(QEvent::Type type, QPointF at, Qt::MouseButtons buttons,
                 Qt::MouseButton button = Qt::NoButton) {
    QMouseEvent event(type, at, viewport().mapToGlobal(at), button, buttons, Qt::NoModifier);
    QApplication::sendEvent(&viewport(), &event);
  }

  // Drags center k by `by` pixels with the pen (pressure) or the mouse (pressure < 0) and
  // returns how far it moved in the edited frame once committed.
  float strokeMoves(int k, QPointF by, double pressure) {
    const QPointF at = screenPosition(k);
    const Eigen::Vector3f before = edit().session()->center(window_.currentFrame(), k);
    QSignalSpy committed(&edit(), &EditController::committed);
    if (pressure >= 0) {
      sendTablet(QEvent::TabletPress, at, pressure);
      for (int i = 1; i <= 6; ++i)
        sendTablet(QEvent::TabletMove, at + by * (i / 6.0), pressure);
      sendTablet(QEvent::TabletRelease, at + by, pressure);
    } else {
      sendMouse(QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
      for (int i = 1; i <= 6; ++i)
        sendMouse(QEvent::MouseMove, at + by * (i / 6.0), Qt::LeftButton);
      sendMouse(QEvent::MouseButtonRelease, at + by, Qt::NoButton, Qt::LeftButton);
    }
    EXPECT_TRUE(committed.wait(20000)) << errors_.join("; ").toStdString();
    return (edit().session()->center(window_.currentFrame(), k) - before).norm();
  }

  QPointingDevice pen_{QStringLiteral("test pen"),
                       7,
                       QInputDevice::DeviceType::Stylus,
                       QPointingDevice::PointerType::Pen,
                       QInputDevice::Capability::Position | QInputDevice::Capability::Pressure,
                       1,
                       2};
  test::ScratchDir scratch_;
  Sequence sequence_;
  MainWindow window_;
  QStringList errors_;
};

TEST_F(TabletTest, PenPressureScalesTheStrokesStrength) {
  window_.findChild<BrushPanel*>("brushPanel")->setPressureTarget(PressureTarget::Strength);
  const BrushSettings user = edit().brushSettings();
  ASSERT_FLOAT_EQ(user.brush.strength, 1.0f);
  const int k = frontCenter();

  const float byMouse = strokeMoves(k, QPointF(40, -20), -1.0);
  ASSERT_GT(byMouse, 0.05f);
  EXPECT_FLOAT_EQ(edit().document()->log().back().brush.strength, 1.0f);
  edit().undo();

  const float byPen = strokeMoves(k, QPointF(40, -20), 0.4);
  EXPECT_FLOAT_EQ(edit().document()->log().back().brush.strength, 0.4f);
  EXPECT_NEAR(byPen / byMouse, 0.4f, 0.02f);
  EXPECT_FALSE(viewport().isPenDown());
  EXPECT_DOUBLE_EQ(viewport().penPressure(), 1.0);
  // The user's settings are back, and the dock never showed the scaled ones.
  EXPECT_FLOAT_EQ(edit().brushSettings().brush.strength, 1.0f);
  EXPECT_DOUBLE_EQ(
      window_.findChild<BrushPanel*>("brushPanel")->findChild<QDoubleSpinBox*>("strength")->value(),
      1.0);
}

TEST_F(TabletTest, PenPressureCanScaleTheRadiusInstead) {
  window_.findChild<BrushPanel*>("brushPanel")->setPressureTarget(PressureTarget::Radius);
  EXPECT_EQ(QSettings().value(QStringLiteral("tablet/pressureScales")).toInt(), 2);
  const double radius = edit().brushSettings().brush.falloff.radius;
  const int k = frontCenter();
  strokeMoves(k, QPointF(30, 0), 0.5);
  const Stroke& stroke = edit().document()->log().back();
  EXPECT_DOUBLE_EQ(stroke.brush.falloff.radius, 0.5 * radius);
  EXPECT_FLOAT_EQ(stroke.brush.strength, 1.0f);
  EXPECT_DOUBLE_EQ(edit().brushSettings().brush.falloff.radius, radius);
}

TEST_F(TabletTest, WithPressureOffThePenDragsAtFullStrength) {
  window_.findChild<BrushPanel*>("brushPanel")->setPressureTarget(PressureTarget::None);
  strokeMoves(frontCenter(), QPointF(30, 0), 0.2);
  EXPECT_FLOAT_EQ(edit().document()->log().back().brush.strength, 1.0f);
}

TEST_F(TabletTest, APenStrokeOfThePaintToolKeepsWhatItPainted) {
  // The pressure scales the brush during the stroke and the user's settings come back at
  // the release: the mask painted meanwhile must survive both.
  window_.findChild<BrushPanel*>("brushPanel")->setPressureTarget(PressureTarget::Strength);
  edit().input().setTool(EditTool::Paint);
  window_.findChild<MaskPanel*>("maskPanel")->setMode(PaintMode::Lock);
  window_.findChild<MaskPanel*>("maskPanel")
      ->findChild<QDoubleSpinBox*>("paintRadius")
      ->setValue(0.0);
  const int k = frontCenter();
  const QPointF at = screenPosition(k);
  sendTablet(QEvent::TabletPress, at, 0.5);
  for (int i = 0; i < 3; ++i)
    sendTablet(QEvent::TabletMove, at, 0.5);
  sendTablet(QEvent::TabletRelease, at, 0.5);
  EXPECT_EQ(edit().brushSettings().brush.locked, std::vector<int32_t>{k});
  EXPECT_FLOAT_EQ(edit().brushSettings().brush.strength, 1.0f);
  EXPECT_TRUE(edit().document()->log().empty());
}

}  // namespace
}  // namespace tvm
