// The rotate and scale tools and the transform dock in a real window: a drag inside the
// pivot handle turns (or scales) the edited frame about the pivot, checked against the
// closed-form rotation about the view axis; typed values commit as one undo step; the status
// bar reports the commit's stages.
#include <gtest/gtest.h>

#include <vtkCamera.h>
#include <vtkRenderer.h>
#include <Eigen/Geometry>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTest>
#include <cmath>
#include <numbers>

#include "app/gui/edit_tool_actions.h"
#include "app/gui/editing_fixture.h"
#include "app/gui/transform_dock.h"
#include "pipeline/edit/falloff.h"
#include "widgets/brush_panel.h"
#include "widgets/elided_label.h"
#include "widgets/pivot_handle.h"
#include "widgets/sample_sequence.h"
#include "widgets/transform_panel.h"

namespace tvm {
namespace {

using test::qpath;
using test::testOutput;

class TransformToolsTest : public test::EditingFixture {
 protected:
  // Every center takes the whole motion, so the edited frame turns rigidly.
  void useConstantBrush() {
    BrushSettings settings = edit().brushSettings();
    settings.brush.falloff = Falloff::constant();
    edit().setBrushSettings(settings);
  }

  // Switches the tool with its shortcut, as a user would (shortcuts need the window active).
  void pressToolKey(Qt::Key key) {
    window_.activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(&window_));
    QTest::keyClick(&window_, key);
  }

  // Clicks center k (outside any handle) to make it the pivot.
  void choosePivot(int k) {
    const QPointF at = screenPosition(k);
    sendMouse(QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
    sendMouse(QEvent::MouseButtonRelease, at, Qt::NoButton, Qt::LeftButton);
    ASSERT_EQ(edit().selectedCenter(), k);
    ASSERT_FALSE(edit().input().isDragging());
  }

  Eigen::Vector3d eye() {
    double e[3];
    viewport().renderer()->GetActiveCamera()->GetPosition(e);
    return {e[0], e[1], e[2]};
  }
};

TEST_F(TransformToolsTest, DraggingAroundThePivotRotatesEveryFrameAboutTheViewAxis) {
  const Sequence sequence = test::makeSphereSequence({});
  open(sequence);
  useConstantBrush();
  pressToolKey(Qt::Key_E);
  EXPECT_EQ(edit().input().tool(), EditTool::Rotate);
  EXPECT_TRUE(window_.findChild<EditToolActions*>("editTools")->rotate()->isChecked());
  const int pivot = frontCenter();
  choosePivot(pivot);
  EXPECT_TRUE(edit().hasSession());
  const QImage before = viewport().grabViewport();

  // Press 60 px right of the pivot and go round it to 50° counter-clockwise
  // on screen (Qt's y points down, so up is −y).
  const QPointF center = screenPosition(pivot);
  const double radius = 60.0, turn = 50.0 * std::numbers::pi / 180.0;
  std::vector<QPointF> path;
  for (int i = 0; i <= 10; ++i) {
    const double a = turn * i / 10.0;
    path.push_back(center + QPointF(radius * std::cos(a), -radius * std::sin(a)));
  }
  QSignalSpy committed(&edit(), &EditController::committed);
  QSignalSpy previews(&edit().input(), &EditInput::previewChanged);
  dragAlong(path);
  EXPECT_GE(previews.count(), 10);
  ASSERT_TRUE(committed.wait(20000)) << errors_.join("; ").toStdString();
  window_.grab().save(qpath(testOutput() / "edit-rotate-tool.png"));
  EXPECT_GT(test::differingPixels(before, viewport().grabViewport()), 200);

  // The stroke: about the pivot, around the line of sight, by the angle the mouse turned
  // (integer mouse pixels at 60 px: within a degree).
  const EditSession& session = *edit().session();
  const std::vector<Stroke> log = edit().document()->log();
  ASSERT_EQ(log.size(), 1u);
  const auto* rotate = std::get_if<RotateAbout>(&log.front().operation);
  ASSERT_NE(rotate, nullptr);
  EXPECT_EQ(rotate->pivotCenter, pivot);
  const Eigen::Vector3d p0 = sequence.frames[0].centers->row(pivot).transpose().cast<double>();
  const Eigen::Vector3d lineOfSight = (eye() - p0).normalized();
  EXPECT_GT(rotate->axis.cast<double>().normalized().dot(lineOfSight), 0.9999);
  EXPECT_NEAR(rotate->angle, turn, 1.0 * std::numbers::pi / 180.0);

  // Closed form: every center of every frame turned by the mouse's angle about the line of
  // sight through the pivot of that frame (the frames are translated copies, so the carry
  // is the same turn).
  const Eigen::Matrix3d r = Eigen::AngleAxisd(turn, lineOfSight).toRotationMatrix();
  for (int f = 0; f < session.frameCount(); ++f) {
    const Points& c0 = *sequence.frames[f].centers;
    const Eigen::Vector3d p = c0.row(pivot).transpose().cast<double>();
    for (int k = 0; k < c0.rows(); ++k) {
      const Eigen::Vector3d c = c0.row(k).transpose().cast<double>();
      const Eigen::Vector3d expected = p + r * (c - p);
      const Eigen::Vector3d seen = session.center(f, k).cast<double>();
      // A degree of angle error moves a center by 1.7 % of its distance from the pivot.
      EXPECT_LT((seen - expected).norm(), 0.018 * (c - p).norm() + 1e-5)
          << "frame " << f << " center " << k;
    }
    EXPECT_FALSE(test::sameBits(session.vertices(f), sequence.frames[f].vertices)) << f;
  }
  // On screen the centers went counter-clockwise around the pivot.
  const int other = (pivot + 1) % sequence.frames[0].centers->rows();
  const QPointF was =
      screenPosition(sequence.frames[0].centers->row(other).transpose().cast<double>()) - center;
  const QPointF now = screenPosition(other) - center;
  const double seenTurn = std::atan2(-now.y(), now.x()) - std::atan2(-was.y(), was.x());
  EXPECT_GT(std::remainder(seenTurn, 2 * std::numbers::pi), 0.0);

  // One undo step restores everything.
  edit().undo();
  for (int f = 0; f < session.frameCount(); ++f)
    EXPECT_TRUE(test::sameBits(session.vertices(f), sequence.frames[f].vertices)) << f;
}

TEST_F(TransformToolsTest, DraggingAwayFromThePivotScalesAboutIt) {
  const Sequence sequence = test::makeSphereSequence({});
  open(sequence);
  useConstantBrush();
  pressToolKey(Qt::Key_R);
  EXPECT_EQ(edit().input().tool(), EditTool::Scale);
  const int pivot = frontCenter();
  choosePivot(pivot);
  ASSERT_TRUE(window_.findChild<TransformDock*>() != nullptr);
  const QPointF center = screenPosition(pivot);
  QSignalSpy committed(&edit(), &EditController::committed);
  // From 40 px to 60 px: a factor of 1.5.
  drag(center + QPointF(40, 0), center + QPointF(60, 0), 5);
  ASSERT_TRUE(committed.wait(20000)) << errors_.join("; ").toStdString();
  const EditSession& session = *edit().session();
  const std::vector<Stroke> log = edit().document()->log();
  const auto* scale = std::get_if<ScaleAbout>(&log.back().operation);
  ASSERT_NE(scale, nullptr);
  EXPECT_NEAR(scale->factor, 1.5f, 0.04f);
  const Points& c0 = *sequence.frames[0].centers;
  const Eigen::Vector3f p = c0.row(pivot).transpose();
  for (int k = 0; k < c0.rows(); ++k) {
    const Eigen::Vector3f c = c0.row(k).transpose();
    EXPECT_LT((session.center(0, k) - (p + 1.5f * (c - p))).norm(), 0.04f * (c - p).norm() + 1e-5f)
        << "center " << k;
  }
  // The dock shows the factor that was applied.
  EXPECT_NEAR(window_.findChild<TransformDock*>("transform")->panel()->factorBox()->value(),
              scale->factor, 1e-3);
}

TEST_F(TransformToolsTest, TypedValuesCommitAsOneStepAndTheStatusBarShowsTheStages) {
  const Sequence sequence = test::makeSphereSequence({});
  open(sequence);
  TransformPanel* panel = window_.findChild<TransformDock*>("transform")->panel();
  EXPECT_FALSE(panel->applyButton()->isEnabled());  // nothing selected
  const int k = frontCenter();
  edit().setSelectedCenter(k);
  EXPECT_TRUE(panel->applyButton()->isEnabled());

  // Move: the effector moves by exactly the typed translation in the edited frame.
  panel->translationBox(1)->setValue(0.25);
  QSignalSpy committed(&edit(), &EditController::committed);
  QTest::mouseClick(panel->applyButton(), Qt::LeftButton);
  ASSERT_TRUE(committed.wait(20000)) << errors_.join("; ").toStdString();
  const EditSession& session = *edit().session();
  const Eigen::Vector3f moved =
      session.center(0, k) - sequence.frames[0].centers->row(k).transpose();
  EXPECT_NEAR(moved.x(), 0.0f, 1e-6f);
  EXPECT_NEAR(moved.y(), 0.25f, 1e-6f);
  EXPECT_NEAR(moved.z(), 0.0f, 1e-6f);
  EXPECT_EQ(edit().history().applied, 1);
  const QString status = window_.findChild<ElidedLabel*>("commitReport")->text();
  for (const char* stage : {"carry", "spread", "surface"})
    EXPECT_TRUE(status.contains(stage)) << status.toStdString();
  // A permanent widget: a later message does not replace it; on a narrow window it is
  // elided inside the bar and the tooltip holds the whole report.
  window_.statusBar()->showMessage(QStringLiteral("something else"));
  EXPECT_EQ(window_.findChild<ElidedLabel*>("commitReport")->text(), status);
  const QSize wide = window_.size();
  window_.resize(520, wide.height());
  QTRY_VERIFY(window_.findChild<ElidedLabel*>("commitReport")->isElided());
  window_.findChild<ElidedLabel*>("commitReport")->repaint();
  EXPECT_EQ(window_.findChild<ElidedLabel*>("commitReport")->toolTip(), status);
  EXPECT_TRUE(window_.statusBar()->rect().contains(
      window_.findChild<ElidedLabel*>("commitReport")->geometry()));
  window_.resize(wide);

  // Rotate 90° about world y, typed: the closed form in the edited frame, constant brush.
  BrushSettings settings = edit().brushSettings();
  settings.brush.falloff = Falloff::constant();
  edit().setBrushSettings(settings);
  edit().input().setTool(EditTool::Rotate);
  panel->angleBox()->setValue(90.0);
  panel->axisBox()->setCurrentIndex(static_cast<int>(TransformValues::Axis::Y));
  const Points before = session.centers(0);
  QTest::mouseClick(panel->applyButton(), Qt::LeftButton);
  ASSERT_TRUE(committed.wait(20000));
  EXPECT_EQ(edit().history().applied, 2);
  const Eigen::Matrix3f r =
      Eigen::AngleAxisf(std::numbers::pi_v<float> / 2, Eigen::Vector3f::UnitY()).toRotationMatrix();
  const Eigen::Vector3f p = before.row(k).transpose();
  for (int j = 0; j < before.rows(); ++j) {
    const Eigen::Vector3f expected = p + r * (before.row(j).transpose() - p);
    EXPECT_LT((session.center(0, j) - expected).norm(), 1e-4f) << "center " << j;
  }
  // Each typed commit is one undo step.
  edit().undo();
  EXPECT_TRUE(test::sameBits(session.centers(0), before));
  edit().undo();
  EXPECT_TRUE(test::sameBits(session.centers(0), *sequence.frames[0].centers));
}

TEST_F(TransformToolsTest, TheDockShowsTheDragTranslationLive) {
  const Sequence sequence = test::makeSphereSequence({});
  open(sequence);
  const int k = frontCenter();
  const QPointF at = screenPosition(k);
  sendMouse(QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
  ASSERT_TRUE(edit().input().isDragging());
  sendMouse(QEvent::MouseMove, at + QPointF(40, 0), Qt::LeftButton);
  TransformPanel* panel = window_.findChild<TransformDock*>("transform")->panel();
  for (int a = 0; a < 3; ++a)
    EXPECT_NEAR(panel->translationBox(a)->value(), edit().input().dragTranslation()[a], 1e-4);
  EXPECT_GT(edit().input().dragTranslation().norm(), 0.01f);
  QSignalSpy committed(&edit(), &EditController::committed);
  sendMouse(QEvent::MouseButtonRelease, at + QPointF(40, 0), Qt::NoButton, Qt::LeftButton);
  ASSERT_TRUE(committed.wait(20000));
}

}  // namespace
}  // namespace tvm
