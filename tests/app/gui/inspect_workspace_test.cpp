// The Inspect workspace in real windows (issue 15): a sequence with one center pushed out of
// the body, measured on the worker; colouring by "outside" puts that center's pixels at the
// top of the colour map, a click on a plot point moves the timeline, a review note survives
// a reopen, and the outliers table's row frames its center.
#include <gtest/gtest.h>

#include <vtkCamera.h>
#include <vtkRenderer.h>
#include <vtkScalarsToColors.h>
#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableView>
#include <QTest>
#include <filesystem>
#include <fstream>
#include <memory>

#include "app/gui/edit_controller.h"
#include "app/gui/inspect/inspect_scene.h"
#include "app/gui/inspect/inspect_state_paths.h"
#include "app/gui/inspect/inspect_workspace.h"
#include "app/gui/main_window.h"
#include "pipeline/edit/operation.h"
#include "pipeline/quality/review_file.h"
#include "support/test_paths.h"
#include "widgets/center_trail_presenter.h"
#include "widgets/centers_presenter.h"
#include "widgets/frame_marks_bar.h"
#include "widgets/frame_metrics_chart.h"
#include "widgets/mesh_presenter.h"
#include "widgets/metric_centers_presenter.h"
#include "widgets/pixel_checks.h"
#include "widgets/sample_sequence.h"
#include "widgets/timeline_widget.h"
#include "widgets/vtk_viewport.h"

namespace tvm {
namespace {

namespace fs = std::filesystem;

constexpr int kFrames = 6;
constexpr int kPushed = 0;                              // the center put outside the body
const Eigen::Vector3f kPushedOffset{0.0f, 0.0f, 1.6f};  // toward the default camera

QString qpath(const fs::path& path) {
  return QString::fromStdString(path.string());
}

// Spheres whose center kPushed sits outside the surface in every frame, with a tracking.json
// that asks for a coarse grid (the metrics then take a fraction of a second).
fs::path writeOutlierFolder(const fs::path& folder) {
  test::SphereSequenceOptions options;
  options.frames = kFrames;
  options.centers = 16;
  options.step = {0.1f, 0.0f, 0.0f};
  Sequence sequence = test::makeSphereSequence(options);
  for (int f = 0; f < kFrames; ++f) {
    const Eigen::RowVector3f body = options.step.transpose() * static_cast<float>(f);
    sequence.frames[f].centers->row(kPushed) = body + kPushedOffset.transpose();
  }
  test::writeSequenceFolder(sequence, folder);
  std::ofstream(folder / "tracking.json")
      << R"({"settings": {"voxelization": {"grid": 48, "inside_test": "auto",)"
      << R"( "sequence_voxel_size": true, "winding_beta": 2.0}}})";
  return folder;
}

class InspectWorkspaceTest : public ::testing::Test {
 protected:
  void SetUp() override { folder_ = writeOutlierFolder(scratch_ / "outlier"); }

  // A window on the folder with Inspect on and the metrics measured.
  std::unique_ptr<MainWindow> openInspecting() {
    auto window = std::make_unique<MainWindow>();
    window->setErrorReporter([this](const QString&, const QString& m) { errors_ << m; });
    window->resize(1100, 800);
    window->show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(window.get()));
    EXPECT_TRUE(window->openFolder(qpath(folder_)));
    EXPECT_TRUE(window->waitUntilReady()) << errors_.join("; ").toStdString();
    auto* workspace = window->findChild<InspectWorkspace*>(QStringLiteral("inspectWorkspace"));
    EXPECT_NE(workspace, nullptr);
    QSignalSpy measured(workspace, &InspectWorkspace::measured);
    window->findChild<QAction*>(QStringLiteral("inspectMode"))->trigger();
    EXPECT_TRUE(workspace->isActive());
    if (!workspace->measurement()) {
      EXPECT_TRUE(measured.wait(60000));
    }
    return window;
  }

  static InspectWorkspace& workspaceOf(MainWindow& window) {
    return *window.findChild<InspectWorkspace*>(QStringLiteral("inspectWorkspace"));
  }

  Eigen::Vector3d pushedAt(int frame) const {
    return (Eigen::Vector3f(0.1f * static_cast<float>(frame), 0, 0) + kPushedOffset).cast<double>();
  }

  test::ScratchDir scratch_;
  fs::path folder_;
  QStringList errors_;
};

TEST_F(InspectWorkspaceTest, ColouringByOutsideDrawsThePushedCenterInTheTopColour) {
  auto window = openInspecting();
  InspectWorkspace& workspace = workspaceOf(*window);
  ASSERT_NE(workspace.measurement(), nullptr);
  window->model().setMeshOpacity(0.0);
  workspace.setMetric(CenterMetric::Outside);
  auto* combo = window->findChild<QComboBox*>(QStringLiteral("inspectMetric"));
  EXPECT_EQ(combo->currentText().toStdString(), std::string(info(CenterMetric::Outside).label));
  EXPECT_FALSE(combo->itemData(combo->currentIndex(), Qt::ToolTipRole).toString().isEmpty());

  VtkViewport& viewport = *window->viewport();
  const QImage image = viewport.grabViewport();
  double rgb[3];
  workspace.scene().centers().lookupTable()->GetColor(1.0, rgb);
  const QColor top = QColor::fromRgbF(rgb[0], rgb[1], rgb[2]);
  workspace.scene().centers().lookupTable()->GetColor(0.0, rgb);
  const QColor bottom = QColor::fromRgbF(rgb[0], rgb[1], rgb[2]);
  const QPoint p = test::projectToImage(viewport, pushedAt(0), image);
  ASSERT_TRUE(image.rect().contains(p));
  EXPECT_TRUE(test::sameHue(image.pixelColor(p), top, 20))
      << "seen " << image.pixelColor(p).name().toStdString() << ", top "
      << top.name().toStdString();
  EXPECT_FALSE(test::sameHue(image.pixelColor(p), bottom, 20));
  // Only that one is beyond the threshold (drawn larger).
  EXPECT_EQ(workspace.scene().centers().outlierCount(), 1);
}

TEST_F(InspectWorkspaceTest, AClickOnAPlotPointMovesTheTimeline) {
  auto window = openInspecting();
  auto* chart = window->findChild<FrameMetricsChart*>(QStringLiteral("frameMetricsChart"));
  ASSERT_NE(chart, nullptr);
  ASSERT_TRUE(chart->isVisible());
  EXPECT_EQ(chart->frameCount(), kFrames);
  QTest::mouseClick(chart->viewport(), Qt::LeftButton, {}, chart->positionOf(3));
  EXPECT_EQ(window->currentFrame(), 3);
  EXPECT_EQ(window->timeline()->frame(), 3);
  QTest::mouseClick(chart->viewport(), Qt::LeftButton, {}, chart->positionOf(kFrames - 1));
  EXPECT_EQ(window->currentFrame(), kFrames - 1);
}

TEST_F(InspectWorkspaceTest, AReviewNoteSurvivesAReopenAndMarksTheTimeline) {
  {
    auto window = openInspecting();
    window->findChild<QSpinBox*>(QStringLiteral("noteFirstFrame"))->setValue(1);
    window->findChild<QSpinBox*>(QStringLiteral("noteLastFrame"))->setValue(2);
    window->findChild<QLineEdit*>(QStringLiteral("noteCenters"))->setText(QStringLiteral("0"));
    auto* severity = window->findChild<QComboBox*>(QStringLiteral("noteSeverity"));
    severity->setCurrentIndex(severity->findText(QStringLiteral("major")));
    window->findChild<QLineEdit*>(QStringLiteral("noteComment"))
        ->setText(QStringLiteral("center 0 floats in front of the chest"));
    QTest::mouseClick(window->findChild<QPushButton*>(QStringLiteral("addNote")), Qt::LeftButton);
    window->close();
  }
  EXPECT_FALSE(fs::exists(folder_ / "review.json")) << "the input folder is never written";
  const Review stored = readReviewFile(reviewStatePath(qpath(folder_)));
  ASSERT_EQ(stored.notes.size(), 1u);

  auto window = openInspecting();
  EXPECT_TRUE(workspaceOf(*window).measurement()->metricsFromCache);
  const Review& review = workspaceOf(*window).review();
  ASSERT_EQ(review.notes.size(), 1u);
  const ReviewNote& note = review.notes.front();
  EXPECT_EQ(note.comment, "center 0 floats in front of the chest");
  EXPECT_EQ(note.firstFrame, 1);
  EXPECT_EQ(note.lastFrame, 2);
  EXPECT_EQ(note.centers, std::vector<int>{0});
  EXPECT_EQ(note.severity, NoteSeverity::Major);
  auto* list = window->findChild<QListWidget*>(QStringLiteral("reviewNotes"));
  ASSERT_EQ(list->count(), 1);
  EXPECT_TRUE(list->item(0)->text().contains(QStringLiteral("floats in front")));
  const auto* marks = window->findChild<FrameMarksBar*>(QStringLiteral("reviewMarks"));
  ASSERT_EQ(marks->marks().size(), static_cast<size_t>(kFrames));
  EXPECT_EQ(marks->marks()[0], 0.0f);
  EXPECT_GT(marks->marks()[1], 0.0f);
  EXPECT_GT(marks->marks()[2], 0.0f);
  EXPECT_EQ(marks->marks()[3], 0.0f);
}

TEST_F(InspectWorkspaceTest, TheOutlierRowFramesItsCenter) {
  auto window = openInspecting();
  InspectWorkspace& workspace = workspaceOf(*window);
  workspace.setMetric(CenterMetric::Outside);
  window->model().setCurrentFrame(kFrames - 1);
  auto* table = window->findChild<QTableView*>(QStringLiteral("outliersTable"));
  ASSERT_NE(table, nullptr);
  ASSERT_GE(table->model()->rowCount(), 1);
  table->setCurrentIndex(table->model()->index(0, 0));  // worst first, as a click
  // Outside in every frame: its worst is the first of equals, frame 0.
  EXPECT_EQ(workspace.selectedCenter(), kPushed);
  EXPECT_EQ(window->currentFrame(), 0);
  vtkCamera* camera = window->viewport()->renderer()->GetActiveCamera();
  const Eigen::Vector3d focal(camera->GetFocalPoint());
  EXPECT_LT((focal - pushedAt(0)).norm(), 1e-4);
  const QImage image = window->viewport()->grabViewport();
  const QPoint p = test::projectToImage(*window->viewport(), pushedAt(0), image);
  EXPECT_LE(std::abs(p.x() - image.width() / 2), 2);
  EXPECT_LE(std::abs(p.y() - image.height() / 2), 2);
  // Its trail over the window around frame 0 (frames 0 … 5 of ± 15).
  EXPECT_EQ(workspace.scene().trail().pointCount(), kFrames);
}

TEST_F(InspectWorkspaceTest, ExportsTheReportWithTheReview) {
  auto window = openInspecting();
  window->findChild<QLineEdit*>(QStringLiteral("noteComment"))->setText(QStringLiteral("wobbly"));
  QTest::mouseClick(window->findChild<QPushButton*>(QStringLiteral("addNote")), Qt::LeftButton);
  // File > Export QA report…, there once the metrics are.
  auto* action = window->findChild<QAction*>(QStringLiteral("exportQaReport"));
  ASSERT_NE(action, nullptr);
  EXPECT_TRUE(action->isEnabled());
  EXPECT_TRUE(window->menuBar()->actions().front()->menu()->actions().contains(action));
  const fs::path out = scratch_ / "qa.html";
  workspaceOf(*window).exportReport(out);
  std::ifstream in(out);
  const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(html.find("<html"), std::string::npos);
  EXPECT_NE(html.find("wobbly"), std::string::npos);
  for (CenterMetric m : workspaceOf(*window).measurement()->table.available())
    EXPECT_NE(html.find(std::string(info(m).label)), std::string::npos) << info(m).key;
}

TEST_F(InspectWorkspaceTest, ASavedCopyCarriesTheReview) {
  auto window = openInspecting();
  window->editController().jobs().waitUntilPrepared();
  window->findChild<QLineEdit*>(QStringLiteral("noteComment"))->setText(QStringLiteral("slides"));
  QTest::mouseClick(window->findChild<QPushButton*>(QStringLiteral("addNote")), Qt::LeftButton);
  auto* verdict = window->findChild<QComboBox*>(QStringLiteral("verdict"));
  verdict->setCurrentIndex(verdict->findText(QStringLiteral("needs-retracking")));
  emit verdict->activated(verdict->currentIndex());  // as a choice in the list
  const fs::path copy = scratch_ / "saved";
  QSignalSpy saved(&window->editController(), &EditController::saved);
  ASSERT_TRUE(window->saveAs(copy));
  ASSERT_TRUE(saved.wait(30000));
  const Review written = readReviewFile(copy / "review.json");
  EXPECT_EQ(written, workspaceOf(*window).review());
  ASSERT_EQ(written.notes.size(), 1u);
  EXPECT_EQ(written.notes.front().comment, "slides");
  ASSERT_TRUE(written.verdict.has_value());
  EXPECT_EQ(written.verdict->value, ReviewVerdict::NeedsRetracking);
  EXPECT_FALSE(written.verdict->at.empty());
}

TEST_F(InspectWorkspaceTest, ClosingWhileInspectingKeepsTheEditingLayoutForTheNextStart) {
  openInspecting()->close();
  MainWindow next;  // restores the layout the closed window saved
  next.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&next));
  EXPECT_TRUE(next.findChild<QDockWidget*>(QStringLiteral("brush"))->isVisible());
  EXPECT_FALSE(next.findChild<QDockWidget*>(QStringLiteral("inspect"))->isVisible());
  EXPECT_FALSE(next.findChild<QDockWidget*>(QStringLiteral("qaPlots"))->isVisible());
}

TEST_F(InspectWorkspaceTest, TheSurfaceColouringByCenterDistanceComesAndGoesWithTheMode) {
  auto window = openInspecting();
  auto* box = window->findChild<QCheckBox*>(QStringLiteral("meshByDistance"));
  ASSERT_NE(box, nullptr);
  box->setChecked(true);
  EXPECT_EQ(window->meshPresenter().activeQuantity(), "distance to the nearest center");
  window->findChild<QAction*>(QStringLiteral("inspectMode"))->trigger();  // back to editing
  EXPECT_FALSE(workspaceOf(*window).isActive());
  EXPECT_EQ(window->meshPresenter().activeQuantity(), "");
  EXPECT_TRUE(window->centersPresenter().isVisible());
}

TEST_F(InspectWorkspaceTest, AnEditMeasuresAgainAndAnUndoGivesTheFirstFiguresBack) {
  auto window = openInspecting();
  InspectWorkspace& workspace = workspaceOf(*window);
  EditController& edit = window->editController();
  edit.jobs().waitUntilPrepared();
  const CenterMetricsTable first = workspace.measurement()->table;
  // A measurement may be delivered while waiting for the commit: count, then wait if none.
  QSignalSpy measured(&workspace, &InspectWorkspace::measured);
  QSignalSpy committed(&edit, &EditController::committed);
  ASSERT_TRUE(edit.commit(edit.strokeOf(TranslateCenter{5, Eigen::Vector3f(0, 0.25f, 0)})));
  ASSERT_TRUE(committed.wait(30000));
  ASSERT_TRUE(measured.count() > 0 || measured.wait(60000));
  ASSERT_NE(workspace.measurement(), nullptr);
  EXPECT_FALSE(workspace.measurement()->metricsFromCache);  // other centers: another key
  EXPECT_NE(workspace.measurement()->table, first);
  // Undo: the first centers again, and their figures.
  measured.clear();
  edit.undo();
  ASSERT_TRUE(measured.count() > 0 || measured.wait(60000));
  const CenterMetricsTable& again = workspace.measurement()->table;
  ASSERT_EQ(again.available(), first.available());
  for (CenterMetric m : first.available())
    for (size_t v = 0; v < first.values(m).size(); ++v)
      ASSERT_NEAR(again.values(m)[v], first.values(m)[v], 1e-5f) << info(m).key << " " << v;
}

TEST_F(InspectWorkspaceTest, CancelMeasuresNothingAndCachesNothing) {
  // A fine grid: voxelizing takes long enough to cancel on the way.
  std::ofstream(folder_ / "tracking.json")
      << R"({"settings": {"voxelization": {"grid": 512, "inside_test": "auto",)"
      << R"( "sequence_voxel_size": true, "winding_beta": 2.0}}})";
  MainWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  ASSERT_TRUE(window.openFolder(qpath(folder_)));
  ASSERT_TRUE(window.waitUntilReady());
  InspectWorkspace& workspace = workspaceOf(window);
  window.findChild<QAction*>(QStringLiteral("inspectMode"))->trigger();
  ASSERT_TRUE(workspace.isMeasuring());
  auto* cancel = window.findChild<QPushButton*>(QStringLiteral("inspectCancel"));
  ASSERT_TRUE(cancel->isVisible());
  QTest::mouseClick(cancel, Qt::LeftButton);
  workspace.waitForMeasurement();
  EXPECT_FALSE(workspace.isMeasuring());
  EXPECT_EQ(workspace.measurement(), nullptr);
  EXPECT_FALSE(fs::exists(metricsCachePath(qpath(folder_))));
  EXPECT_TRUE(window.findChild<QLabel*>(QStringLiteral("inspectStatus"))
                  ->text()
                  .startsWith(QStringLiteral("Cancelled")));
}

}  // namespace
}  // namespace tvm
