// The viewer end to end in a real window: open a sequence folder on the worker thread, check
// the screenshot where the geometry projects, scrub, and fail cleanly on bad input.
#include <gtest/gtest.h>

#include <vtkCamera.h>
#include <vtkRenderer.h>
#include <QDir>
#include <QElapsedTimer>
#include <QLabel>
#include <QSignalSpy>
#include <QSlider>
#include <QStatusBar>
#include <QTest>
#include <algorithm>
#include <fstream>
#include <vector>

#include "app/gui/edit_controller.h"
#include "app/gui/main_window.h"
#include "pipeline/edit/affinity.h"
#include "support/test_paths.h"
#include "widgets/centers_presenter.h"
#include "widgets/mesh_presenter.h"
#include "widgets/pixel_checks.h"
#include "widgets/sample_sequence.h"
#include "widgets/timeline_widget.h"
#include "widgets/vtk_viewport.h"

namespace tvm {
namespace {

QString qpath(const std::filesystem::path& path) {
  return QString::fromStdString(path.string());
}

// Folder for screenshots a person can look at after the run.
std::filesystem::path testOutput() {
  const std::filesystem::path folder = std::filesystem::path(TVM_BINARY_DIR) / "test-output";
  std::filesystem::create_directories(folder);
  return folder;
}

class MainWindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    window_.setErrorReporter(
        [this](const QString&, const QString& message) { errors_ << message; });
    window_.resize(900, 700);
    window_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window_));
  }

  // Writes `sequence` to a folder, opens it through File > Open's path and waits.
  void openWritten(const Sequence& sequence) {
    const std::filesystem::path folder = scratch_ / "spheres";
    test::writeSequenceFolder(sequence, folder);
    QSignalSpy loaded(&window_, &MainWindow::sequenceLoaded);
    ASSERT_TRUE(window_.openFolder(qpath(folder)));
    ASSERT_TRUE(loaded.wait(20000)) << "errors: " << errors_.join("; ").toStdString();
    ASSERT_TRUE(errors_.isEmpty()) << errors_.join("; ").toStdString();
  }

  test::ScratchDir scratch_;
  MainWindow window_;
  QStringList errors_;
};

TEST_F(MainWindowTest, DrawsTheMeshAndTheCentersWhereTheyProject) {
  const Sequence sequence = test::makeSphereSequence({});
  openWritten(sequence);
  ASSERT_NE(window_.model().sequence(), nullptr);
  EXPECT_EQ(window_.model().frameCount(), 4);
  EXPECT_EQ(window_.currentFrame(), 0);
  QTest::qWait(50);  // let the status bar lay out its new texts
  window_.grab().save(qpath(testOutput() / "viewer-spheres.png"));

  VtkViewport& viewport = *window_.viewport();
  const QColor background = test::backgroundColor(viewport);

  // Opaque mesh: every vertex lands on a mesh pixel (the far side's behind the near side),
  // except on the silhouette, where a vertex may fall just outside the rasterized edge.
  window_.model().setMeshOpacity(1.0);
  QImage image = viewport.grabViewport();
  double eye[3];
  viewport.renderer()->GetActiveCamera()->GetPosition(eye);
  const Points& vertices = sequence.frames[0].vertices;
  int inside = 0, onMesh = 0;
  for (Eigen::Index v = 0; v < vertices.rows(); ++v) {
    const Eigen::Vector3d x = vertices.row(v).transpose().cast<double>();
    const Eigen::Vector3d normal = x.normalized();  // the sphere is centred at the origin
    const Eigen::Vector3d toEye = (Eigen::Vector3d(eye[0], eye[1], eye[2]) - x).normalized();
    if (std::abs(normal.dot(toEye)) < 0.2) continue;
    const QPoint p = test::projectToImage(viewport, x, image);
    ASSERT_TRUE(image.rect().contains(p)) << "the camera does not frame the mesh";
    ++inside;
    if (test::differs(image.pixelColor(p), background)) ++onMesh;
  }
  ASSERT_GT(inside, vertices.rows() / 2);
  EXPECT_EQ(onMesh, inside);
  // Corners stay background.
  EXPECT_FALSE(test::differs(image.pixelColor(2, 2), background));

  // Hidden mesh: each projected center shows the centers' colour.
  window_.model().setMeshOpacity(0.0);
  image = viewport.grabViewport();
  const QColor expected = window_.centersPresenter().color();
  const Points& centers = *sequence.frames[0].centers;
  int coloured = 0;
  for (Eigen::Index k = 0; k < centers.rows(); ++k) {
    const QPoint p =
        test::projectToImage(viewport, centers.row(k).transpose().cast<double>(), image);
    ASSERT_TRUE(image.rect().contains(p));
    const QColor seen = image.pixelColor(p);
    if (test::sameHue(seen, expected)) ++coloured;
  }
  EXPECT_EQ(coloured, centers.rows());
  window_.model().setMeshOpacity(0.55);
}

// What --screenshot captures: once waitUntilReady returns, the document is prepared, the
// brush has the sequence's own radius (3 mean center spacings, not the 1.0 placeholder) and
// no job is shown; the camera holds every frame (a body whose head leaves frame 0's box).
TEST_F(MainWindowTest, WaitUntilReadyReturnsWithThePreparedDocumentAndTheWholeSequenceInView) {
  test::SphereSequenceOptions options;
  options.frames = 6;
  Sequence sequence = test::makeSphereSequence(options);
  // The last frame rises far above the first one's bounds.
  sequence.frames.back().vertices.col(1).array() += 3.0f;
  sequence.frames.back().centers->col(1).array() += 3.0f;
  const std::filesystem::path folder = scratch_ / "rising";
  test::writeSequenceFolder(sequence, folder);
  ASSERT_TRUE(window_.openFolder(qpath(folder)));
  ASSERT_TRUE(window_.waitUntilReady()) << errors_.join("; ").toStdString();
  EditController& edit = window_.editController();
  ASSERT_TRUE(edit.hasSession());
  EXPECT_FALSE(edit.isBusy());
  const double spacing = edit.session()->trajectoryAffinity().spacing();
  EXPECT_DOUBLE_EQ(edit.brushSettings().brush.falloff.radius, 3.0 * spacing);
  // Every frame's box is inside the view frustum: its corners project inside the viewport.
  vtkRenderer* renderer = window_.viewport()->renderer();
  int outside = 0;
  for (const Frame& frame : sequence.frames)
    for (Eigen::Index v = 0; v < frame.vertices.rows(); ++v) {
      const Eigen::RowVector3f p = frame.vertices.row(v);
      renderer->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
      renderer->WorldToView();
      double view[3];
      renderer->GetViewPoint(view);
      if (std::abs(view[0]) > 1.0 || std::abs(view[1]) > 1.0) ++outside;
    }
  EXPECT_EQ(outside, 0) << "vertices out of view";
  // Frames count from 0, as on the command line. The label follows frame changes at ~10 Hz
  // (rate-limited), so it may show the new frame a moment later.
  window_.model().setCurrentFrame(5);
  const auto* timelineLabel = window_.timeline()->findChild<QLabel*>(QStringLiteral("frame"));
  ASSERT_NE(timelineLabel, nullptr);
  EXPECT_TRUE(
      QTest::qWaitFor([&] { return timelineLabel->text() == QStringLiteral("5 / 5"); }, 2000))
      << timelineLabel->text().toStdString();
}

TEST_F(MainWindowTest, ScrubbingShowsTheFrameAndKeepsTheCamera) {
  const Sequence sequence = test::makeSphereSequence({});
  openWritten(sequence);
  window_.model().setMeshOpacity(1.0);
  window_.fitCamera(true);  // keep all four frames in view
  VtkViewport& viewport = *window_.viewport();
  const QColor background = test::backgroundColor(viewport);

  QImage first = viewport.grabViewport();
  const auto c0 = test::foregroundCentroid(first, background);
  ASSERT_TRUE(c0.has_value());
  vtkCamera* camera = viewport.renderer()->GetActiveCamera();
  double position[3], focal[3], up[3];
  camera->GetPosition(position);
  camera->GetFocalPoint(focal);
  camera->GetViewUp(up);

  // As the user would: drag the timeline slider to frame 3.
  window_.timeline()->slider()->setValue(3);
  EXPECT_EQ(window_.currentFrame(), 3);
  const QImage third = viewport.grabViewport();
  const auto c3 = test::foregroundCentroid(third, background);
  ASSERT_TRUE(c3.has_value());

  double after[3];
  camera->GetPosition(after);
  for (int i = 0; i < 3; ++i)
    EXPECT_DOUBLE_EQ(after[i], position[i]);
  camera->GetFocalPoint(after);
  for (int i = 0; i < 3; ++i)
    EXPECT_DOUBLE_EQ(after[i], focal[i]);
  camera->GetViewUp(after);
  for (int i = 0; i < 3; ++i)
    EXPECT_DOUBLE_EQ(after[i], up[i]);

  // The picture moved by the projected translation of the sphere's center.
  const Eigen::Vector3d center0 = Eigen::Vector3d::Zero();
  const Eigen::Vector3d center3 = (3.0f * test::SphereSequenceOptions{}.step).cast<double>();
  const QPoint p0 = test::projectToImage(viewport, center0, third);
  const QPoint p3 = test::projectToImage(viewport, center3, third);
  const Eigen::Vector2d expected(p3.x() - p0.x(), p3.y() - p0.y());
  const Eigen::Vector2d moved = *c3 - *c0;
  ASSERT_GT(expected.norm(), 20.0) << "the test's translation is too small to see";
  EXPECT_LT((moved - expected).norm(), 0.1 * expected.norm() + 2.0)
      << "moved " << moved.transpose() << ", expected " << expected.transpose();
}

TEST_F(MainWindowTest, ABadFolderReportsAnErrorAndKeepsTheWindow) {
  const std::filesystem::path folder = scratch_ / "broken";
  std::filesystem::create_directories(folder / "meshes");
  std::ofstream(folder / "meshes" / "mesh_0000.obj") << "v 0 0 0\nv 1 0\nf 1 2 3\n";
  QSignalSpy failed(&window_, &MainWindow::loadFailed);
  ASSERT_TRUE(window_.openFolder(qpath(folder)));
  ASSERT_TRUE(failed.wait(20000));
  ASSERT_EQ(errors_.size(), 1);
  EXPECT_FALSE(errors_.front().isEmpty());
  EXPECT_TRUE(errors_.front().contains("mesh_0000.obj")) << errors_.front().toStdString();
  EXPECT_EQ(window_.model().sequence(), nullptr);
  EXPECT_FALSE(window_.isLoading());

  // A folder that does not exist fails the same way.
  ASSERT_TRUE(window_.openFolder(qpath(scratch_ / "missing")));
  ASSERT_TRUE(failed.wait(20000));
  EXPECT_EQ(errors_.size(), 2);
  // And the window still renders.
  EXPECT_FALSE(window_.viewport()->grabViewport().isNull());
}

TEST_F(MainWindowTest, ASequenceWithoutCentersOpensAndSaysItNeedsTracking) {
  test::SphereSequenceOptions options;
  options.centers = 0;
  openWritten(test::makeSphereSequence(options));
  ASSERT_NE(window_.model().sequence(), nullptr);
  EXPECT_FALSE(window_.model().sequence()->hasCenters());
  EXPECT_TRUE(window_.statusBar()->currentMessage().contains("tracking"))
      << window_.statusBar()->currentMessage().toStdString();
  EXPECT_EQ(window_.centersPresenter().centerCount(), 0);
  EXPECT_GT(window_.meshPresenter().vertexCount(), 0);
}

TEST_F(MainWindowTest, PlaybackAdvancesAtTheSequenceRate) {
  test::SphereSequenceOptions options;
  options.frames = 10;
  openWritten(test::makeSphereSequence(options));
  TimelineWidget& timeline = *window_.timeline();
  EXPECT_DOUBLE_EQ(timeline.fps(), 25.0);  // from settings.xml
  QElapsedTimer clock;
  clock.start();
  timeline.play();
  ASSERT_TRUE(timeline.isPlaying());
  QTRY_VERIFY_WITH_TIMEOUT(window_.currentFrame() >= 5, 5000);
  timeline.pause();
  const double seconds = clock.elapsed() / 1000.0;
  // 5 frames at 25 fps take 0.2 s; allow a slow software renderer but not a stuck timer.
  EXPECT_GE(seconds, 0.15);
  EXPECT_FALSE(timeline.isPlaying());
}

// Space, the arrow keys, Home and End drive the timeline from anywhere in the window.
TEST_F(MainWindowTest, PlaybackKeysStepPlayAndJump) {
  test::SphereSequenceOptions options;
  options.frames = 6;
  openWritten(test::makeSphereSequence(options));
  window_.activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(&window_));
  QTest::keyClick(&window_, Qt::Key_Right);
  EXPECT_EQ(window_.currentFrame(), 1);
  QTest::keyClick(&window_, Qt::Key_End);
  EXPECT_EQ(window_.currentFrame(), 5);
  QTest::keyClick(&window_, Qt::Key_Left);
  EXPECT_EQ(window_.currentFrame(), 4);
  QTest::keyClick(&window_, Qt::Key_Home);
  EXPECT_EQ(window_.currentFrame(), 0);
  QTest::keyClick(&window_, Qt::Key_Space);
  EXPECT_TRUE(window_.timeline()->isPlaying());
  QTest::keyClick(&window_, Qt::Key_Space);
  EXPECT_FALSE(window_.timeline()->isPlaying());
}

// The status bar's labels stay whole widgets inside the bar at a narrow window, side by
// side, shortened with an ellipsis rather than cut; a wide window shows them in full.
TEST_F(MainWindowTest, StatusBarLabelsFitANarrowWindow) {
  test::SphereSequenceOptions options;
  options.frames = 3;
  openWritten(test::makeSphereSequence(options));
  auto labels = [&] {
    std::vector<QLabel*> shown;
    for (QLabel* label : window_.statusBar()->findChildren<QLabel*>())
      if (label->isVisible() && !label->text().isEmpty()) shown.push_back(label);
    std::sort(shown.begin(), shown.end(),
              [](QLabel* a, QLabel* b) { return a->geometry().left() < b->geometry().left(); });
    return shown;
  };
  for (const int width : {1400, 760, 560}) {
    window_.resize(width, 600);
    QTest::qWait(50);  // let the layout settle
    ASSERT_LE(window_.width(), std::max(width, window_.minimumSizeHint().width()));
    const QRect bar = window_.statusBar()->rect();
    const std::vector<QLabel*> shown = labels();
    ASSERT_GE(shown.size(), 3u) << "name, frame and counts";
    for (size_t i = 0; i < shown.size(); ++i) {
      const QRect r = shown[i]->geometry();
      EXPECT_TRUE(bar.contains(r))
          << "width " << width << ": " << shown[i]->text().toStdString() << " at " << r.left()
          << ".." << r.right() << " of " << bar.width();
      EXPECT_GE(r.width(), shown[i]->minimumSizeHint().width()) << shown[i]->text().toStdString();
      if (i > 0) {
        EXPECT_GE(r.left(), shown[i - 1]->geometry().right()) << "overlap";
      }
      if (width == 1400) {
        // The whole text fits.
        EXPECT_GE(r.width(), shown[i]->fontMetrics().horizontalAdvance(shown[i]->text()))
            << shown[i]->text().toStdString();
      }
    }
  }
  window_.resize(900, 700);
}

}  // namespace
}  // namespace tvm
