// The paint tool (P) and the Paint dock in a real window: painting weights around a center
// (checked against a brute-force distance test) and seeing them in the overlay, a locked
// center staying bit-identical through a commit that moves its neighbour, and the dock's
// clear and invert buttons.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QMenu>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <algorithm>
#include <cmath>
#include <limits>

#include "app/gui/edit_controller.h"
#include "app/gui/edit_tool_actions.h"
#include "app/gui/main_window.h"
#include "app/gui/mask_painter.h"
#include "app/gui/paint_fixture.h"
#include "widgets/brush_presenter.h"
#include "widgets/centers_presenter.h"
#include "widgets/mask_panel.h"
#include "widgets/pixel_checks.h"
#include "widgets/sample_sequence.h"

namespace tvm {
namespace {

using test::qpath;
using test::sameBits;
using test::testOutput;

using PaintToolTest = test::PaintFixture;

TEST_F(PaintToolTest, PaintingSetsTheWeightsWithinTheRadiusAndTheOverlayShowsThem) {
  openSpheres();
  // The default radius is one mean center spacing: brute force over every frame's centers.
  double sum = 0;
  int pairs = 0;
  for (const Frame& frame : sequence_.frames) {
    const Points& c = *frame.centers;
    for (int i = 0; i < c.rows(); ++i) {
      double nearest = std::numeric_limits<double>::max();
      for (int j = 0; j < c.rows(); ++j)
        if (j != i) nearest = std::min(nearest, (c.row(i) - c.row(j)).cast<double>().norm());
      sum += nearest, ++pairs;
    }
  }
  EXPECT_NEAR(panel().radius(), sum / pairs, 1e-4);
  pressToolKey(Qt::Key_P);
  ASSERT_EQ(edit().input().tool(), EditTool::Paint);
  EXPECT_TRUE(window_.findChild<EditToolActions*>("editTools")->paint()->isChecked());
  // The paint tool shows what it paints without being asked.
  EXPECT_EQ(window_.findChild<MaskPainter*>("maskPainter")->coloring(),
            CenterColoring::PaintedWeights);
  EXPECT_EQ(window_.centersPresenter().activeQuantity(), "paint");
  panel().setMode(PaintMode::Weight);
  panel().findChild<QDoubleSpinBox*>("paintValue")->setValue(0.0);
  panel().findChild<QDoubleSpinBox*>("paintRadius")->setValue(0.6);

  const int k = frontCenter();
  const QPoint at = screenPosition(k).toPoint();
  // Hovering with the paint tool shows the paint radius around the center.
  sendMouse(QEvent::MouseMove, at, Qt::NoButton);
  EXPECT_EQ(edit().input().hoveredCenter(), k);
  EXPECT_TRUE(window_.brushPresenter().radiusVisible());
  sendMouse(QEvent::MouseMove, QPointF(3, 3), Qt::NoButton);
  EXPECT_FALSE(window_.brushPresenter().radiusVisible());
  const QImage before = viewport().grabViewport();
  QSignalSpy committed(&edit(), &EditController::committed);
  click(k);
  sendMouse(QEvent::MouseMove, QPointF(3, 3), Qt::NoButton);  // no hover highlight on k
  EXPECT_TRUE(errors_.isEmpty()) << errors_.join("; ").toStdString();

  // Brute force: every center within 0.6 of center k in the current frame, and no other.
  const std::vector<float> paint = edit().brushSettings().brush.paint;
  const Points& centers = *sequence_.frames[0].centers;
  ASSERT_EQ(static_cast<int>(paint.size()), centers.rows());
  int painted = 0;
  for (int i = 0; i < centers.rows(); ++i) {
    const double d = (centers.row(i) - centers.row(k)).cast<double>().norm();
    EXPECT_FLOAT_EQ(paint[static_cast<size_t>(i)], d <= 0.6 ? 0.0f : 1.0f) << "center " << i;
    if (d <= 0.6) ++painted;
  }
  EXPECT_GE(painted, 2) << "the radius reaches no neighbour";
  // Painting is not an edit: nothing was committed (the stroke is an undo step of its own).
  EXPECT_EQ(committed.count(), 0);
  EXPECT_TRUE(edit().document()->log().empty());

  // Viridis: weight 1 was yellow, 0 is dark violet.
  const QImage after = viewport().grabViewport();
  after.save(qpath(testOutput() / "paint-weights.png"));
  window_.grab().save(qpath(testOutput() / "paint-weights-window.png"));
  const QColor was = before.pixelColor(at), seen = after.pixelColor(at);
  EXPECT_GT(was.green(), 150) << was.name().toStdString();
  EXPECT_TRUE(test::differs(was, seen, 40))
      << was.name().toStdString() << " " << seen.name().toStdString();
  EXPECT_LT(seen.green(), 100) << seen.name().toStdString();

  // The painted weights are in the brush of the next stroke (and so in the edit log).
  window_.findChild<EditToolActions*>("editTools")->move()->trigger();
  EXPECT_EQ(window_.findChild<MaskPainter*>("maskPainter")->coloring(), CenterColoring::Falloff);
  panel().setColoring(CenterColoring::PaintedWeights);
  EXPECT_EQ(window_.centersPresenter().activeQuantity(), "paint");
  // The View menu's choice is the dock's.
  QMenu* colourBy = nullptr;
  for (QMenu* menu : window_.findChildren<QMenu*>())
    if (menu->title() == QStringLiteral("&Colour centers by")) colourBy = menu;
  ASSERT_NE(colourBy, nullptr);
  ASSERT_EQ(colourBy->actions().size(), 3);
  EXPECT_TRUE(colourBy->actions()[1]->isChecked());
  colourBy->actions()[2]->trigger();
  EXPECT_EQ(panel().coloring(), CenterColoring::LockMask);
  EXPECT_EQ(window_.centersPresenter().activeQuantity(), "locks");
}

TEST_F(PaintToolTest, ALockedCenterStaysBitIdenticalWhenItsNeighbourIsDragged) {
  openSpheres();
  const int k = frontCenter();
  const int m = pickableNeighbour(k);
  ASSERT_GE(m, 0);

  pressToolKey(Qt::Key_P);
  panel().setMode(PaintMode::Lock);
  panel().findChild<QDoubleSpinBox*>("paintRadius")->setValue(0.0);  // only the picked center
  EXPECT_EQ(window_.findChild<MaskPainter*>("maskPainter")->coloring(), CenterColoring::LockMask);
  click(k);
  EXPECT_EQ(edit().brushSettings().brush.locked, std::vector<int32_t>{k});
  EXPECT_EQ(panel().findChild<QLabel*>("locked")->text(), QStringLiteral("1 of 60 centers locked"));
  // The lock mask colours k red, the others neutral grey.
  sendMouse(QEvent::MouseMove, QPointF(3, 3), Qt::NoButton);
  const QImage image = viewport().grabViewport();
  image.save(qpath(testOutput() / "paint-locks.png"));
  const QColor locked = image.pixelColor(screenPosition(k).toPoint());
  const QColor free = image.pixelColor(screenPosition(m).toPoint());
  EXPECT_TRUE(test::sameHue(locked, QColor(230, 13, 13))) << locked.name().toStdString();
  EXPECT_LT(std::abs(free.red() - free.blue()), 30) << free.name().toStdString();

  // Without the lock, dragging m would move k: the brush reaches it.
  Brush unlocked = edit().brushSettings().brush;
  unlocked.locked.clear();
  const Points& centers = *sequence_.frames[0].centers;
  const Eigen::Vector3f origin = centers.row(m).transpose();
  std::vector<float> weights;
  spreadWeights(centers, std::span<const Eigen::Vector3f>(&origin, 1), unlocked, {}, weights);
  ASSERT_GT(weights[static_cast<size_t>(k)], 0.01f);

  pressToolKey(Qt::Key_W);
  ASSERT_EQ(edit().input().tool(), EditTool::Move);
  QSignalSpy committed(&edit(), &EditController::committed);
  const QPointF from = screenPosition(m);
  drag(from, from + QPointF(50, -30));
  ASSERT_TRUE(committed.wait(20000)) << errors_.join("; ").toStdString();
  EXPECT_TRUE(errors_.isEmpty()) << errors_.join("; ").toStdString();
  const EditSession& session = *edit().session();
  const std::vector<Stroke> log = edit().document()->log();
  ASSERT_EQ(log.size(), 1u);
  EXPECT_EQ(log.back().brush.locked, std::vector<int32_t>{k});
  // The lock stroke's own row (an undo step), then the edit's.
  ASSERT_EQ(edit().history().texts.size(), 2);
  EXPECT_EQ(edit().history().texts.front(), QStringLiteral("Lock (1 center)"));
  EXPECT_TRUE(edit().history().texts.back().contains(QStringLiteral(", 1 locked")))
      << edit().history().texts.back().toStdString();
  for (int f = 0; f < session.frameCount(); ++f) {
    const Points& original = *sequence_.frames[static_cast<size_t>(f)].centers;
    const Points now = session.centers(f);
    EXPECT_TRUE(sameBits(now.row(k), original.row(k))) << "frame " << f;
    EXPECT_GT((now.row(m) - original.row(m)).norm(), 0.05f) << "frame " << f;
  }
}

TEST_F(PaintToolTest, TheDockClearsAndInvertsTheMask) {
  openSpheres();
  pressToolKey(Qt::Key_P);
  const int k = frontCenter();
  panel().setMode(PaintMode::Lock);
  panel().findChild<QDoubleSpinBox*>("paintRadius")->setValue(0.6);
  click(k);
  panel().setMode(PaintMode::Weight);
  panel().findChild<QDoubleSpinBox*>("paintValue")->setValue(0.25);
  click(k);
  const std::vector<int32_t> locked = edit().brushSettings().brush.locked;
  ASSERT_FALSE(locked.empty());
  ASSERT_FALSE(edit().brushSettings().brush.paint.empty());

  // Invert: exactly the centers that were not locked.
  panel().findChild<QPushButton*>("invertLocks")->click();
  const std::vector<int32_t> inverted = edit().brushSettings().brush.locked;
  EXPECT_EQ(inverted.size() + locked.size(), 60u);
  for (const int32_t i : locked)
    EXPECT_EQ(std::count(inverted.begin(), inverted.end(), i), 0) << "center " << i;
  EXPECT_EQ(panel().findChild<QLabel*>("locked")->text(),
            QStringLiteral("%1 of 60 centers locked").arg(inverted.size()));

  panel().findChild<QPushButton*>("clearLocks")->click();
  EXPECT_TRUE(edit().brushSettings().brush.locked.empty());
  EXPECT_EQ(panel().findChild<QLabel*>("locked")->text(), QStringLiteral("0 of 60 centers locked"));
  EXPECT_FALSE(edit().brushSettings().brush.paint.empty()) << "clearing locks kept the weights";
  panel().findChild<QPushButton*>("clearWeights")->click();
  EXPECT_TRUE(edit().brushSettings().brush.paint.empty());

  // A drag paints every center it passes, from the first to the last.
  const int m = pickableNeighbour(k);
  ASSERT_GE(m, 0);
  panel().findChild<QDoubleSpinBox*>("paintRadius")->setValue(0.0);
  dragAlong({screenPosition(k), screenPosition(m)});
  const std::vector<float> dragged = edit().brushSettings().brush.paint;
  ASSERT_EQ(dragged.size(), 60u);
  EXPECT_FLOAT_EQ(dragged[static_cast<size_t>(k)], 0.25f);
  EXPECT_FLOAT_EQ(dragged[static_cast<size_t>(m)], 0.25f);
  EXPECT_TRUE(edit().document()->log().empty()) << "painting committed an edit";
  panel().findChild<QPushButton*>("clearWeights")->click();
  const std::vector<float> shown = paintedWeights(edit().document()->mask(), 60);
  EXPECT_EQ(std::count(shown.begin(), shown.end(), 1.0f), 60);
}

TEST_F(PaintToolTest, AStrokeBesideTheCentersPaintsTheNearestOneOnScreen) {
  openSpheres();
  pressToolKey(Qt::Key_P);
  panel().setMode(PaintMode::Lock);
  panel().findChild<QDoubleSpinBox*>("paintRadius")->setValue(0.0);
  // Just right of the rightmost center on screen, where no center is under the mouse.
  const int count = static_cast<int>(window_.model().frame()->centers->rows());
  int rightmost = 0;
  for (int i = 1; i < count; ++i)
    if (screenPosition(i).x() > screenPosition(rightmost).x()) rightmost = i;
  const QPointF at = screenPosition(rightmost) + QPointF(14, 0);
  ASSERT_EQ(window_.centersPresenter().pick(
                static_cast<int>(std::lround(at.x())),
                viewport().height() - 1 - static_cast<int>(std::lround(at.y()))),
            -1);
  int nearest = -1;
  double best = std::numeric_limits<double>::max();
  for (int i = 0; i < count; ++i) {
    const QPointF d = screenPosition(i) - at;
    if (std::hypot(d.x(), d.y()) < best) best = std::hypot(d.x(), d.y()), nearest = i;
  }
  sendMouse(QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
  sendMouse(QEvent::MouseButtonRelease, at, Qt::NoButton, Qt::LeftButton);
  EXPECT_EQ(edit().brushSettings().brush.locked, std::vector<int32_t>{nearest});

  // Far from every center a press orbits the camera and paints nothing.
  panel().findChild<QPushButton*>("clearLocks")->click();
  sendMouse(QEvent::MouseButtonPress, QPointF(5, 5), Qt::LeftButton, Qt::LeftButton);
  sendMouse(QEvent::MouseButtonRelease, QPointF(5, 5), Qt::NoButton, Qt::LeftButton);
  EXPECT_TRUE(edit().brushSettings().brush.locked.empty());
}

}  // namespace
}  // namespace tvm
