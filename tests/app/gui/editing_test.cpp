// Editing with the mouse in a real window: press–drag–release on a center where it projects,
// the commit reaching every frame on the worker, undo/redo from the Edit menu's shortcuts,
// the falloff colours on hover, save and load back, the unsaved-changes question, and
// cancelling a commit. (The drag-preview rate and commit time: `tvm-studio --measure`.)
#include <gtest/gtest.h>

#include <vtkCamera.h>
#include <vtkRenderer.h>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QListWidget>
#include <QMimeData>
#include <QMouseEvent>
#include <QProgressBar>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTest>
#include <QToolButton>
#include <QUrl>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "app/gui/edit_controller.h"
#include "app/gui/editing_fixture.h"
#include "app/gui/main_window.h"
#include "pipeline/edit/time_window.h"
#include "pipeline/formats/sequence_loader.h"
#include "support/test_paths.h"
#include "widgets/brush_panel.h"
#include "widgets/brush_presenter.h"
#include "widgets/centers_presenter.h"
#include "widgets/history_panel.h"
#include "widgets/pixel_checks.h"
#include "widgets/sample_sequence.h"
#include "widgets/timeline_widget.h"
#include "widgets/view_plane_drag.h"
#include "widgets/vtk_viewport.h"

namespace tvm {
namespace {

using test::differingPixels;
using test::qpath;
using test::sameBits;
using test::testOutput;
using EditingTest = test::EditingFixture;

TEST_F(EditingTest, DraggingACenterEditsEveryFrameAndUndoRestoresItExactly) {
  const Sequence sequence = test::makeSphereSequence({});
  open(sequence);
  const int k = frontCenter();
  const QPointF at = screenPosition(k);
  ASSERT_TRUE(viewport().rect().contains(at.toPoint()));
  EXPECT_EQ(window_.centersPresenter().pick(
                static_cast<int>(std::lround(at.x())),
                viewport().height() - 1 - static_cast<int>(std::lround(at.y()))),
            k);
  const QImage before = viewport().grabViewport();

  QSignalSpy committed(&edit(), &EditController::committed);
  QSignalSpy previews(&edit().input(), &EditInput::previewChanged);
  drag(at, at + QPointF(60, -30));
  EXPECT_GE(previews.count(), 8);
  EXPECT_EQ(edit().selectedCenter(), k);
  ASSERT_TRUE(committed.wait(20000)) << errors_.join("; ").toStdString();
  EXPECT_TRUE(errors_.isEmpty()) << errors_.join("; ").toStdString();
  EXPECT_TRUE(edit().jobs().bindsAhead());  // a small sequence is bound in the background

  // The center moved right and up on screen, in every frame, and so did the surface.
  const EditSession& session = *edit().session();
  for (int f = 0; f < session.frameCount(); ++f) {
    const Eigen::Vector3f moved =
        session.center(f, k) - sequence.frames[f].centers->row(k).transpose();
    EXPECT_GT(moved.norm(), 0.05f) << "frame " << f;
    EXPECT_FALSE(sameBits(session.vertices(f), sequence.frames[f].vertices)) << "frame " << f;
    // What the viewer shows is the session's state.
    EXPECT_TRUE(sameBits(window_.model().sequence()->frames[f].vertices, session.vertices(f)));
  }
  const QImage after = viewport().grabViewport();
  window_.grab().save(qpath(testOutput() / "edit-after-drag.png"));
  EXPECT_GT(differingPixels(before, after), 200);
  EXPECT_TRUE(window_.isWindowModified());
  EXPECT_EQ(window_.findChild<HistoryPanel*>("historyPanel")->list()->count(),
            2);  // Original + the stroke
  EXPECT_TRUE(window_.findChild<HistoryPanel*>("historyPanel")
                  ->list()
                  ->item(1)
                  ->text()
                  .contains("gaussian"));

  // Ctrl+Z restores every frame bit for bit; Ctrl+Y brings the edit back. Shortcuts need
  // the window active.
  const std::vector<Points> edited = currentVertices();
  window_.activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(&window_));
  QTest::keyClick(&window_, Qt::Key_Z, Qt::ControlModifier);
  for (int f = 0; f < session.frameCount(); ++f) {
    EXPECT_TRUE(sameBits(session.vertices(f), sequence.frames[f].vertices)) << "frame " << f;
    EXPECT_TRUE(sameBits(session.centers(f), *sequence.frames[f].centers)) << "frame " << f;
    EXPECT_TRUE(
        sameBits(window_.model().sequence()->frames[f].vertices, sequence.frames[f].vertices));
  }
  EXPECT_FALSE(window_.isWindowModified());
  EXPECT_FALSE(window_.undoAction()->isEnabled());
  QTest::keyClick(&window_, Qt::Key_Y, Qt::ControlModifier);
  for (int f = 0; f < session.frameCount(); ++f)
    EXPECT_TRUE(sameBits(session.vertices(f), edited[f])) << "frame " << f;
  // Ctrl+Shift+Z is redo too; the history dock goes back to the original by its first row.
  QTest::keyClick(&window_, Qt::Key_Z, Qt::ControlModifier);
  QTest::keyClick(&window_, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_EQ(edit().history().applied, 1);
  window_.findChild<HistoryPanel*>("historyPanel")->list()->setCurrentRow(0);
  EXPECT_EQ(edit().history().applied, 0);
  for (int f = 0; f < session.frameCount(); ++f)
    EXPECT_TRUE(sameBits(session.vertices(f), sequence.frames[f].vertices)) << "frame " << f;
}

TEST_F(EditingTest, NoEditingDuringPlaybackAndSteppingAwayDropsTheDrag) {
  test::SphereSequenceOptions options;
  options.frames = 6;
  open(test::makeSphereSequence(options));
  const int k = frontCenter();
  const QPointF at = screenPosition(k);
  window_.timeline()->play();
  EXPECT_FALSE(edit().canEdit());
  // A press on a center orbits the camera instead.
  sendMouse(QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
  EXPECT_FALSE(edit().input().isDragging());
  sendMouse(QEvent::MouseButtonRelease, at, Qt::NoButton, Qt::LeftButton);
  window_.timeline()->pause();
  window_.model().setCurrentFrame(0);
  EXPECT_TRUE(edit().canEdit());

  sendMouse(QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
  ASSERT_TRUE(edit().input().isDragging());
  sendMouse(QEvent::MouseMove, at + QPointF(30, 0), Qt::LeftButton);
  window_.model().setCurrentFrame(1);
  EXPECT_FALSE(edit().input().isDragging());
  sendMouse(QEvent::MouseButtonRelease, at + QPointF(30, 0), Qt::NoButton, Qt::LeftButton);
  EXPECT_FALSE(edit().isBusy());
  EXPECT_EQ(edit().history().applied, 0);
  EXPECT_FALSE(window_.isWindowModified());
}

TEST_F(EditingTest, HoldingXConstrainsTheDragToTheXAxis) {
  const Sequence sequence = test::makeSphereSequence({});
  open(sequence);
  const int k = frontCenter();
  const QPointF at = screenPosition(k);
  QSignalSpy committed(&edit(), &EditController::committed);
  QTest::keyPress(&viewport(), Qt::Key_X);
  EXPECT_EQ(viewport().heldAxis(), 0);
  drag(at, at + QPointF(40, -40), 4);
  QTest::keyRelease(&viewport(), Qt::Key_X);
  ASSERT_TRUE(committed.wait(20000));
  const Eigen::Vector3f moved =
      edit().session()->center(0, k) - sequence.frames[0].centers->row(k).transpose();
  EXPECT_GT(std::abs(moved.x()), 0.05f);
  EXPECT_EQ(moved.y(), 0.0f);
  EXPECT_EQ(moved.z(), 0.0f);
}

TEST_F(EditingTest, HoveringACenterColoursTheOverlayByTheBrushFalloff) {
  test::SphereSequenceOptions options;
  options.centers = 60;
  open(test::makeSphereSequence(options));
  // The dock writes into the model: a radius wide enough to reach the neighbours.
  window_.findChild<BrushPanel*>("brushPanel")
      ->findChild<QDoubleSpinBox*>("brushRadius")
      ->setValue(0.6);
  EXPECT_DOUBLE_EQ(edit().brushSettings().brush.falloff.radius, 0.6);
  window_.model().setMeshOpacity(0.0);
  const int k = frontCenter();
  const QPointF at = screenPosition(k);
  sendMouse(QEvent::MouseMove, at, Qt::NoButton);
  EXPECT_EQ(edit().input().hoveredCenter(), k);
  EXPECT_EQ(window_.centersPresenter().activeQuantity(), "falloff");
  EXPECT_TRUE(window_.brushPresenter().radiusVisible());
  EXPECT_TRUE(window_.brushPresenter().hoverVisible());
  const std::vector<float> weights = edit().falloffWeights(0, k);
  EXPECT_FLOAT_EQ(weights[k], 1.0f);
  int between = 0;
  for (float w : weights)
    if (w > 0.05f && w < 0.95f) ++between;
  EXPECT_GT(between, 0) << "the radius reaches no neighbour";

  const QImage image = viewport().grabViewport();
  image.save(qpath(testOutput() / "edit-hover-falloff.png"));
  window_.grab().save(qpath(testOutput() / "edit-hover-falloff-window.png"));
  // Viridis: the hovered center is yellow (weight 1), a far one dark violet (weight 0).
  const QPoint p = at.toPoint();
  const QColor seen = image.pixelColor(p);
  EXPECT_GT(seen.green(), 150) << seen.name().toStdString();
  EXPECT_GT(seen.red(), 120) << seen.name().toStdString();

  // Leaving the centers clears the colours and the brush.
  sendMouse(QEvent::MouseMove, QPointF(3, 3), Qt::NoButton);
  EXPECT_EQ(edit().input().hoveredCenter(), -1);
  EXPECT_EQ(window_.centersPresenter().activeQuantity(), "");
  EXPECT_FALSE(window_.brushPresenter().radiusVisible());
}

TEST_F(EditingTest, SaveWritesAFolderThatLoadsBackWithTheEdit) {
  const Sequence sequence = test::makeSphereSequence({});
  open(sequence);
  EXPECT_TRUE(window_.windowTitle().contains("spheres"));
  EXPECT_FALSE(window_.isWindowModified());
  Stroke stroke;
  stroke.operation = TranslateCenter{3, Eigen::Vector3f(0.0f, 0.2f, 0.0f)};
  stroke.brush = edit().brushSettings().brush;
  QSignalSpy committed(&edit(), &EditController::committed);
  ASSERT_TRUE(edit().commit(stroke));
  ASSERT_TRUE(committed.wait(20000));
  EXPECT_TRUE(window_.isWindowModified());

  // The default target is beside the input, never the input.
  const std::filesystem::path suggested =
      edit().document()->defaultSaveTarget(std::chrono::system_clock::now());
  EXPECT_EQ(suggested.parent_path(), folder_.parent_path());
  EXPECT_NE(suggested, folder_);

  QSignalSpy saved(&edit(), &EditController::saved);
  const std::filesystem::path target = scratch_ / "edited";
  ASSERT_TRUE(window_.saveAs(target));
  ASSERT_TRUE(saved.wait(20000)) << errors_.join("; ").toStdString();
  EXPECT_FALSE(window_.isWindowModified());
  const Sequence back = loadSequence(target);
  ASSERT_EQ(back.frameCount(), sequence.frameCount());
  for (int f = 0; f < back.frameCount(); ++f) {
    const Points& expected = edit().session()->vertices(f);
    ASSERT_EQ(back.frames[f].vertices.rows(), expected.rows());
    EXPECT_LT((back.frames[f].vertices - expected).cwiseAbs().maxCoeff(), 1e-4f);
    EXPECT_GT((back.frames[f].vertices - sequence.frames[f].vertices).cwiseAbs().maxCoeff(), 0.01f);
    EXPECT_LT((back.frames[f].centers->row(3) - edit().session()->centers(f).row(3))
                  .cwiseAbs()
                  .maxCoeff(),
              1e-4f);
  }
  EXPECT_TRUE(std::filesystem::exists(target / "edits.json"));

  // Unsaved edits: closing asks; Cancel keeps the window, Discard closes it.
  ASSERT_TRUE(edit().commit(stroke));
  ASSERT_TRUE(committed.wait(20000));
  int asked = 0;
  window_.setUnsavedChangesHook([&asked] {
    ++asked;
    return MainWindow::UnsavedAnswer::Cancel;
  });
  EXPECT_FALSE(window_.close());
  EXPECT_EQ(asked, 1);
  EXPECT_TRUE(window_.isVisible());
  window_.setUnsavedChangesHook([&asked] {
    ++asked;
    return MainWindow::UnsavedAnswer::Discard;
  });
  EXPECT_TRUE(window_.close());
  EXPECT_EQ(asked, 2);
}

TEST_F(EditingTest, TheTimelineMarksTheFramesAnEditReached) {
  test::SphereSequenceOptions options;
  options.frames = 7;
  open(test::makeSphereSequence(options));
  EXPECT_TRUE(window_.timeline()->frameMarks().empty() ||
              *std::max_element(window_.timeline()->frameMarks().begin(),
                                window_.timeline()->frameMarks().end()) == 0.0f);
  Stroke stroke;
  stroke.frame = 3;
  stroke.operation = TranslateCenter{1, Eigen::Vector3f(0.0f, 0.2f, 0.0f)};
  stroke.brush = edit().brushSettings().brush;
  stroke.carry.window = {WindowShape::Linear, 2.0};  // frames 2, 3, 4
  QSignalSpy committed(&edit(), &EditController::committed);
  ASSERT_TRUE(edit().commit(stroke));
  ASSERT_TRUE(committed.wait(20000));
  const std::vector<float> marks = window_.timeline()->frameMarks();
  ASSERT_EQ(marks.size(), 7u);
  EXPECT_FLOAT_EQ(marks[3], 1.0f);
  EXPECT_GT(marks[2], 0.0f);
  EXPECT_GT(marks[4], 0.0f);
  for (int f : {0, 1, 5, 6})
    EXPECT_EQ(marks[f], 0.0f) << "frame " << f;
  window_.grab().save(qpath(testOutput() / "edit-timeline-marks.png"));
  const auto* report = window_.findChild<QLabel*>(QStringLiteral("commitReport"));
  ASSERT_NE(report, nullptr);
  EXPECT_TRUE(report->text().startsWith(QStringLiteral("Edit applied")))
      << report->text().toStdString();
  edit().undo();
  for (float m : window_.timeline()->frameMarks())
    EXPECT_EQ(m, 0.0f);
  // The status bar no longer reports an edit that is undone.
  EXPECT_EQ(report->text(), QStringLiteral("Undone: 0 of 1 steps applied."))
      << report->text().toStdString();
  edit().redo();
  EXPECT_EQ(report->text(), QStringLiteral("Redone: 1 of 1 steps applied."));
}

TEST_F(EditingTest, AFolderDroppedOnTheWindowOpens) {
  const std::filesystem::path folder = scratch_ / "dropped";
  test::writeSequenceFolder(test::makeSphereSequence({}), folder);
  QMimeData mime;
  mime.setUrls({QUrl::fromLocalFile(qpath(folder))});
  QSignalSpy loaded(&window_, &MainWindow::sequenceLoaded);
  QDragEnterEvent enter(QPoint(50, 50), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&window_, &enter);
  EXPECT_TRUE(enter.isAccepted());
  QDropEvent drop(QPointF(50, 50), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&window_, &drop);
  ASSERT_TRUE(loaded.wait(20000));
  EXPECT_EQ(window_.model().folder(), qpath(folder));
  edit().jobs().waitUntilPrepared();
  EXPECT_TRUE(window_.editController().hasSession());
  // It is the newest recent folder, for this window and the next one.
  ASSERT_FALSE(window_.recentFolders().isEmpty());
  EXPECT_EQ(window_.recentFolders().front(), qpath(folder));
  MainWindow next;
  EXPECT_EQ(next.recentFolders().front(), qpath(folder));
}

TEST_F(EditingTest, ASequenceTooLargeToBindAheadIsEditedByScanningItsFrames) {
  // With a budget nothing fits in, no frame is bound ahead: the drag's commit scans every
  // frame but the dragged one (bound when the drag starts, for fast previews), keeps no
  // binding, and gives the vertices of a session bound throughout.
  edit().jobs().setBindAheadBudget(1);
  const Sequence sequence = test::makeSphereSequence({});
  open(sequence);
  EXPECT_FALSE(edit().jobs().bindsAhead());
  EXPECT_FALSE(edit().jobs().isBinding());
  const int k = frontCenter();
  const int dragged = window_.model().currentFrame();
  QSignalSpy committed(&edit(), &EditController::committed);
  drag(screenPosition(k), screenPosition(k) + QPointF(50, -20));
  ASSERT_TRUE(committed.wait(20000)) << errors_.join("; ").toStdString();
  const EditSession& session = *edit().session();
  const std::vector<Stroke> log = edit().document()->log();
  ASSERT_EQ(log.size(), 1u);
  EditSession bound(session.original(), session.settings());
  bound.bindAll();
  bound.commit(log.front());
  int moved = 0;
  for (int f = 0; f < session.frameCount(); ++f) {
    EXPECT_EQ(session.laidOut(f), f == dragged) << "frame " << f;
    EXPECT_TRUE(sameBits(session.vertices(f), bound.vertices(f))) << "frame " << f;
    moved += sameBits(session.vertices(f), session.original().frames[f].vertices) ? 0 : 1;
  }
  EXPECT_EQ(moved, session.frameCount());
}

TEST_F(EditingTest, ACancelledCommitLeavesTheSequenceUnchanged) {
  test::SphereSequenceOptions options;
  options.frames = 40;
  open(test::makeSphereSequence(options));
  const std::vector<Points> original = currentVertices();
  QSignalSpy cancelled(&edit(), &EditController::commitCancelled);
  QSignalSpy committed(&edit(), &EditController::committed);
  Stroke stroke;
  stroke.operation = TranslateCenter{2, Eigen::Vector3f(0.3f, 0.0f, 0.0f)};
  stroke.brush = edit().brushSettings().brush;
  // Found before the race: a search of the window's children takes longer than a commit.
  const auto* cancelButton = window_.findChild<QToolButton*>("cancelJob");
  const auto* progressBar = window_.findChild<QProgressBar*>("jobProgress");
  ASSERT_TRUE(cancelButton && progressBar);
  // Cancel right after the start: the commit looks at the flag before it does anything, so
  // this nearly always wins the race; a commit that finished anyway is undone and retried.
  for (int attempt = 0; attempt < 5 && cancelled.isEmpty(); ++attempt) {
    ASSERT_TRUE(edit().commit(stroke));
    EXPECT_FALSE(edit().canEdit());  // no editing while a commit runs
    EXPECT_FALSE(edit().input().beginDrag(2));
    EXPECT_FALSE(window_.undoAction()->isEnabled());
    EXPECT_TRUE(cancelButton->isVisibleTo(&window_));
    EXPECT_TRUE(progressBar->isVisibleTo(&window_));
    edit().jobs().cancel();
    edit().jobs().wait();
    if (!committed.isEmpty()) {
      committed.clear();
      edit().undo();
    }
  }
  ASSERT_FALSE(cancelled.isEmpty()) << "the commit always finished before the cancel";
  EXPECT_FALSE(cancelButton->isVisibleTo(&window_));
  EXPECT_TRUE(edit().canEdit());
  EXPECT_EQ(edit().history().applied, 0);
  EXPECT_FALSE(window_.isWindowModified());
  for (int f = 0; f < edit().session()->frameCount(); ++f) {
    EXPECT_TRUE(sameBits(edit().session()->vertices(f), original[f])) << "frame " << f;
    EXPECT_TRUE(sameBits(window_.model().sequence()->frames[f].vertices, original[f]));
  }
}

// The brush starts at three mean center spacings, as `tvm edit --radius` does: checked
// against a brute-force spacing (every center's nearest other center, every frame), and the
// dock shows it.
TEST_F(EditingTest, TheBrushRadiusStartsAtThreeMeanCenterSpacings) {
  test::SphereSequenceOptions options;
  options.frames = 4;
  const Sequence sequence = test::makeSphereSequence(options);
  open(sequence);
  double total = 0;
  for (const Frame& frame : sequence.frames) {
    const Points& c = *frame.centers;
    double sum = 0;
    for (Eigen::Index i = 0; i < c.rows(); ++i) {
      double best = std::numeric_limits<double>::max();
      for (Eigen::Index j = 0; j < c.rows(); ++j)
        if (j != i) best = std::min(best, (c.row(i) - c.row(j)).cast<double>().norm());
      sum += best;
    }
    total += sum / static_cast<double>(c.rows());
  }
  const double spacing = total / static_cast<double>(sequence.frames.size());
  ASSERT_GT(spacing, 0.0);
  EXPECT_NEAR(edit().brushSettings().brush.falloff.radius, 3.0 * spacing, 1e-6 * spacing);
  EXPECT_NEAR(window_.findChild<BrushPanel*>("brushPanel")
                  ->findChild<QDoubleSpinBox*>("brushRadius")
                  ->value(),
              3.0 * spacing, 1e-4);
}

// The session's surface binding follows the brush dock: automatic neighbours by default;
// new weights and neighbours chosen while nothing is edited rebuild the session with them,
// keeping the brush radius.
TEST_F(EditingTest, SurfaceSettingsFromTheDockRebuildAnUneditedSession) {
  test::SphereSequenceOptions options;
  options.frames = 3;
  open(test::makeSphereSequence(options));
  ASSERT_TRUE(edit().hasSession());
  EXPECT_EQ(edit().session()->settings().binding.neighbors, 0);
  EXPECT_EQ(edit().session()->settings().binding.weights, BindingWeights::LinearDistance);
  const double radius = edit().brushSettings().brush.falloff.radius;
  BrushPanel& panel = *window_.findChild<BrushPanel*>("brushPanel");
  QSignalSpy changed(&edit(), &EditController::sessionChanged);
  panel.findChild<QComboBox*>("surfaceWeights")->setCurrentIndex(1);  // softmin, as a user would
  edit().jobs().waitUntilPrepared();
  QTRY_VERIFY_WITH_TIMEOUT(edit().hasSession() && !edit().isBusy(), 20000);
  panel.findChild<QSpinBox*>("surfaceNeighbors")->setValue(6);
  edit().jobs().waitUntilPrepared();
  QTRY_VERIFY_WITH_TIMEOUT(edit().hasSession() && !edit().isBusy(), 20000);
  EXPECT_GE(changed.count(), 2);
  EXPECT_EQ(edit().session()->settings().binding.weights, BindingWeights::Softmin);
  EXPECT_EQ(edit().session()->settings().binding.neighbors, 6);
  EXPECT_NEAR(edit().brushSettings().brush.falloff.radius, radius, 1e-4);  // the dock rounds
  EXPECT_EQ(panel.findChild<QSpinBox*>("surfaceNeighbors")->value(), 6);
}

// Once the sequence has edits, they were made with the session's binding: the dock's surface
// boxes are read-only and a change arriving anyway (a preset) leaves the session and the
// brush on the binding in use, so the dock never shows settings that are not applied.
TEST_F(EditingTest, SurfaceSettingsAreFixedOnceTheSequenceHasEdits) {
  test::SphereSequenceOptions options;
  options.frames = 3;
  open(test::makeSphereSequence(options));
  ASSERT_TRUE(edit().hasSession());
  BrushPanel& panel = *window_.findChild<BrushPanel*>("brushPanel");
  EXPECT_TRUE(panel.findChild<QComboBox*>("surfaceWeights")->isEnabled());
  const BindingSettings used = edit().session()->settings().binding;
  Stroke stroke;
  stroke.operation = TranslateCenter{3, Eigen::Vector3f(0.0f, 0.2f, 0.0f)};
  stroke.brush = edit().brushSettings().brush;
  QSignalSpy committed(&edit(), &EditController::committed);
  ASSERT_TRUE(edit().commit(stroke));
  ASSERT_TRUE(committed.wait(20000));
  EXPECT_FALSE(panel.findChild<QComboBox*>("surfaceWeights")->isEnabled());
  EXPECT_FALSE(panel.findChild<QSpinBox*>("surfaceNeighbors")->isEnabled());

  const EditSession* session = edit().session();
  BrushSettings other = edit().brushSettings();
  other.surface = {BindingWeights::Softmin, 6};
  edit().setBrushSettings(other);
  EXPECT_EQ(edit().session(), session);  // not rebuilt: the edit stays
  EXPECT_EQ(edit().history().applied, 1);
  EXPECT_EQ(edit().brushSettings().surface.weights, used.weights);
  EXPECT_EQ(edit().brushSettings().surface.neighbors, used.neighbors);
  EXPECT_EQ(panel.findChild<QComboBox*>("surfaceWeights")->currentIndex(),
            used.weights == BindingWeights::Softmin ? 1 : 0);
  EXPECT_EQ(panel.findChild<QSpinBox*>("surfaceNeighbors")->value(), used.neighbors);
}

}  // namespace
}  // namespace tvm
