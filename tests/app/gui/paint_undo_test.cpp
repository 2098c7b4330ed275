// Paint strokes are undo steps among the edits, in the order the user made them: Ctrl+Z and
// Ctrl+Shift+Z in a real window walk back and forth through a weight stroke, a move and a
// lock drag, each undo restoring the exact previous mask (compared bit for bit with a
// brute-force expectation) and the History dock showing each stroke as its own row.
#include <gtest/gtest.h>

#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <algorithm>
#include <cstring>

#include "app/gui/edit_controller.h"
#include "app/gui/paint_fixture.h"
#include "widgets/history_panel.h"

namespace tvm {
namespace {

using test::sameBits;

class PaintUndoTest : public test::PaintFixture {
 protected:
  void undoKey() {
    window_.activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(&window_));
    QTest::keyClick(&window_, Qt::Key_Z, Qt::ControlModifier);
  }
  void redoKey() {
    window_.activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(&window_));
    QTest::keyClick(&window_, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  }
  Brush brush() { return edit().brushSettings().brush; }
  QStringList dockRows() {
    QStringList rows;
    const QListWidget* list = window_.findChild<HistoryPanel*>("historyPanel")->list();
    for (int i = 0; i < list->count(); ++i)
      rows << list->item(i)->text();
    return rows;
  }
};

TEST_F(PaintUndoTest, CtrlZUndoesPaintStrokesAndEditsInTheUsersOrder) {
  openSpheres();
  const std::vector<Points> original = currentVertices();
  const int k = frontCenter();
  const int m = pickableNeighbour(k);
  ASSERT_GE(m, 0);

  // 1. A weight stroke: brute force, every center within 0.6 of k gets 0.5.
  pressToolKey(Qt::Key_P);
  panel().setMode(PaintMode::Weight);
  panel().findChild<QDoubleSpinBox*>("paintValue")->setValue(0.5);
  panel().findChild<QDoubleSpinBox*>("paintRadius")->setValue(0.6);
  click(k);
  const Points& centers = *sequence_.frames[0].centers;
  std::vector<float> painted(60, 1.0f);
  int within = 0;
  for (int i = 0; i < 60; ++i) {
    if ((centers.row(i) - centers.row(k)).cast<double>().norm() <= 0.6)
      painted[static_cast<size_t>(i)] = 0.5f, ++within;
  }
  ASSERT_GE(within, 2);
  ASSERT_TRUE(sameBits(brush().paint, painted));
  ASSERT_EQ(edit().history().texts,
            QStringList{QStringLiteral("Paint weights 0.5 (%1 centers)").arg(within)});
  EXPECT_FALSE(edit().isDirty()) << "the mask is not part of the saved sequence";
  EXPECT_TRUE(edit().document()->log().empty());

  // 2. A move of m with that mask.
  pressToolKey(Qt::Key_W);
  QSignalSpy committed(&edit(), &EditController::committed);
  drag(screenPosition(m), screenPosition(m) + QPointF(40, -25));
  ASSERT_TRUE(committed.wait(20000)) << errors_.join("; ").toStdString();
  const std::vector<Points> edited = currentVertices();
  ASSERT_FALSE(sameBits(edited, original));

  // 3. A lock drag over two centers: one step, however many moves it has.
  pressToolKey(Qt::Key_P);
  panel().setMode(PaintMode::Lock);
  panel().findChild<QDoubleSpinBox*>("paintRadius")->setValue(0.0);
  const int q = pickableNeighbour(k);
  ASSERT_GE(q, 0);
  dragAlong({screenPosition(k), (screenPosition(k) + screenPosition(q)) / 2, screenPosition(q)});
  const std::vector<int32_t> locks{std::min(k, q), std::max(k, q)};
  ASSERT_EQ(brush().locked, locks);
  ASSERT_TRUE(sameBits(brush().paint, painted)) << "a lock stroke kept the weights";
  const QStringList rows = edit().history().texts;
  ASSERT_EQ(rows.size(), 3);
  EXPECT_TRUE(rows[1].contains(QStringLiteral(", %1 painted").arg(within)))
      << rows[1].toStdString();
  EXPECT_EQ(rows[2], QStringLiteral("Lock (2 centers)"));
  // The History dock: "Original" and a row per step, the paint strokes among them.
  EXPECT_EQ(dockRows(), (QStringList{QStringLiteral("Original"), "1. " + rows[0], "2. " + rows[1],
                                     "3. " + rows[2]}));
  EXPECT_EQ(window_.findChild<HistoryPanel*>("historyPanel")->list()->currentRow(), 3);

  // Ctrl+Z takes back the lock drag, then the move, then the weight stroke.
  undoKey();
  EXPECT_TRUE(brush().locked.empty());
  EXPECT_TRUE(sameBits(brush().paint, painted));
  EXPECT_EQ(edit().document()->log().size(), 1u);
  EXPECT_TRUE(sameBits(currentVertices(), edited));
  undoKey();
  EXPECT_TRUE(edit().document()->log().empty());
  EXPECT_TRUE(sameBits(currentVertices(), original));
  EXPECT_TRUE(sameBits(brush().paint, painted)) << "undoing the move touched the mask";
  undoKey();
  EXPECT_TRUE(brush().paint.empty()) << "the mask before the first stroke: none";
  EXPECT_TRUE(brush().locked.empty());
  EXPECT_FALSE(edit().canUndo());
  EXPECT_EQ(window_.findChild<HistoryPanel*>("historyPanel")->list()->currentRow(), 0);

  // Ctrl+Shift+Z brings them back in the same order.
  redoKey();
  EXPECT_TRUE(sameBits(brush().paint, painted));
  EXPECT_TRUE(edit().document()->log().empty());
  redoKey();
  EXPECT_TRUE(sameBits(currentVertices(), edited));
  EXPECT_TRUE(brush().locked.empty());
  redoKey();
  EXPECT_EQ(brush().locked, locks);
  EXPECT_FALSE(edit().canRedo());

  // The dock's rows go back several steps at once.
  window_.findChild<HistoryPanel*>("historyPanel")->list()->setCurrentRow(0);
  EXPECT_TRUE(brush().paint.empty());
  EXPECT_TRUE(brush().locked.empty());
  EXPECT_TRUE(sameBits(currentVertices(), original));
  window_.findChild<HistoryPanel*>("historyPanel")->list()->setCurrentRow(2);
  EXPECT_TRUE(sameBits(brush().paint, painted));
  EXPECT_TRUE(brush().locked.empty());
  EXPECT_TRUE(sameBits(currentVertices(), edited));

  // The dock's buttons are steps too; a new step drops what was undone (the lock drag).
  panel().findChild<QPushButton*>("invertLocks")->click();
  EXPECT_EQ(brush().locked.size(), 60u);
  EXPECT_FALSE(edit().canRedo());
  panel().findChild<QPushButton*>("clearWeights")->click();
  EXPECT_TRUE(brush().paint.empty());
  ASSERT_EQ(edit().history().texts.size(), 4);
  EXPECT_EQ(edit().history().texts[2], QStringLiteral("Invert locks (60 centers)"));
  EXPECT_EQ(edit().history().texts[3], QStringLiteral("Clear weights (%1 centers)").arg(within));
  undoKey();
  EXPECT_TRUE(sameBits(brush().paint, painted));
  undoKey();
  EXPECT_TRUE(brush().locked.empty());
  EXPECT_TRUE(sameBits(currentVertices(), edited));
  EXPECT_TRUE(errors_.isEmpty()) << errors_.join("; ").toStdString();
}

TEST_F(PaintUndoTest, AStrokeThatChangesNothingIsNoStep) {
  openSpheres();
  pressToolKey(Qt::Key_P);
  panel().setMode(PaintMode::Unlock);  // nothing is locked
  click(frontCenter());
  EXPECT_TRUE(edit().history().texts.isEmpty());
  EXPECT_FALSE(edit().canUndo());
  panel().findChild<QPushButton*>("clearLocks")->click();
  EXPECT_TRUE(edit().history().texts.isEmpty());
}

}  // namespace
}  // namespace tvm
