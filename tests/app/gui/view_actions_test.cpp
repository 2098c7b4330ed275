// The View menu's mesh display and camera actions in a real window: opaque hides the centers
// inside the body, hidden shows every one, the wireframe overlay darkens the pixels where
// the vertices project, flat shading gives each triangle one shade where smooth shading
// varies across it, the choices survive in QSettings, the standard-view shortcuts put the
// camera on the right axis, and "frame all" keeps every frame of the wave clip — raised hand
// included — inside the picture; the keys the menus name are unique and do what they say.
#include <gtest/gtest.h>

#include <vtkCamera.h>
#include <vtkRenderer.h>
#include <QAction>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>
#include <algorithm>
#include <map>

#include "app/gui/edit_controller.h"
#include "app/gui/edit_input.h"
#include "app/gui/main_window.h"
#include "app/gui/view_actions.h"
#include "support/test_paths.h"
#include "synth/humanoid_generator.h"
#include "widgets/centers_presenter.h"
#include "widgets/mesh_presenter.h"
#include "widgets/pixel_checks.h"
#include "widgets/sample_sequence.h"
#include "widgets/vtk_viewport.h"

namespace tvm {
namespace {

QString qpath(const std::filesystem::path& path) {
  return QString::fromStdString(path.string());
}

class ViewActionsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    window_.setErrorReporter(
        [this](const QString&, const QString& message) { errors_ << message; });
    window_.resize(900, 700);
    window_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window_));
  }
  // Other tests expect the default display: leave none of ours behind.
  void TearDown() override { QSettings().remove(QStringLiteral("view")); }

  void open(const std::filesystem::path& folder) {
    QSignalSpy loaded(&window_, &MainWindow::sequenceLoaded);
    ASSERT_TRUE(window_.openFolder(qpath(folder)));
    ASSERT_TRUE(loaded.wait(60000)) << errors_.join("; ").toStdString();
    ASSERT_TRUE(errors_.isEmpty()) << errors_.join("; ").toStdString();
  }
  void openSpheres() {
    sequence_ = test::makeSphereSequence({});
    test::writeSequenceFolder(sequence_, scratch_ / "spheres");
    open(scratch_ / "spheres");
  }

  ViewActions& actions() { return *window_.findChild<ViewActions*>("viewActions"); }
  VtkViewport& viewport() { return *window_.viewport(); }

  Eigen::Vector3d eye() {
    double position[3];
    viewport().renderer()->GetActiveCamera()->GetPosition(position);
    return {position[0], position[1], position[2]};
  }

  // Centers of frame 0 whose pixel has the centers' hue.
  int colouredCenters(const QImage& image) {
    const Points& centers = *sequence_.frames[0].centers;
    int coloured = 0;
    for (Eigen::Index k = 0; k < centers.rows(); ++k) {
      const QPoint p =
          test::projectToImage(viewport(), centers.row(k).transpose().cast<double>(), image);
      if (image.rect().contains(p) &&
          test::sameHue(image.pixelColor(p), window_.centersPresenter().color()))
        ++coloured;
    }
    return coloured;
  }

  // Vertices of frame 0 facing the camera (the sphere is centred at the origin).
  std::vector<Eigen::Vector3d> frontVertices() {
    std::vector<Eigen::Vector3d> front;
    const Points& vertices = sequence_.frames[0].vertices;
    for (Eigen::Index v = 0; v < vertices.rows(); ++v) {
      const Eigen::Vector3d x = vertices.row(v).transpose().cast<double>();
      if (x.normalized().dot((eye() - x).normalized()) > 0.6) front.push_back(x);
    }
    return front;
  }

  test::ScratchDir scratch_;
  Sequence sequence_;
  MainWindow window_;
  QStringList errors_;
};

TEST_F(ViewActionsTest, MeshModesHideOrShowTheCentersInside) {
  openSpheres();
  ASSERT_EQ(actions().meshMode(), ViewActions::MeshMode::Transparent);
  const int centers = static_cast<int>(sequence_.frames[0].centers->rows());

  actions().modeAction(ViewActions::MeshMode::Opaque)->trigger();
  EXPECT_EQ(actions().meshMode(), ViewActions::MeshMode::Opaque);
  EXPECT_DOUBLE_EQ(window_.meshPresenter().effectiveOpacity(), 1.0);
  EXPECT_EQ(colouredCenters(viewport().grabViewport()), 0) << "the opaque surface hides them";

  actions().modeAction(ViewActions::MeshMode::Hidden)->trigger();
  const QImage hidden = viewport().grabViewport();
  EXPECT_EQ(colouredCenters(hidden), centers);
  // Nothing but the centers: the sphere's rim (outside the centers) is background.
  const Eigen::Vector3d rim(0.0, 0.98, 0.0);
  EXPECT_FALSE(test::nearForeground(hidden, test::projectToImage(viewport(), rim, hidden),
                                    test::backgroundColor(viewport())));

  // The transparent mode draws the slider's alpha; moving the slider from another mode
  // switches back to it.
  actions().modeAction(ViewActions::MeshMode::Opaque)->trigger();
  window_.findChild<QSlider*>("meshOpacity")->setValue(20);
  EXPECT_EQ(actions().meshMode(), ViewActions::MeshMode::Transparent);
  EXPECT_NEAR(window_.meshPresenter().effectiveOpacity(), 0.2, 1e-9);
  const QImage transparent = viewport().grabViewport();
  EXPECT_GT(colouredCenters(transparent), 0);
  EXPECT_TRUE(test::nearForeground(transparent, test::projectToImage(viewport(), rim, transparent),
                                   test::backgroundColor(viewport())));

  EXPECT_EQ(QSettings().value(QStringLiteral("view/meshMode")).toString(),
            QStringLiteral("transparent"));
  actions().modeAction(ViewActions::MeshMode::Opaque)->trigger();
  EXPECT_EQ(QSettings().value(QStringLiteral("view/meshMode")).toString(),
            QStringLiteral("opaque"));
}

TEST_F(ViewActionsTest, WireframeOverlayDarkensTheProjectedVertices) {
  openSpheres();
  actions().setMeshMode(ViewActions::MeshMode::Opaque);
  const std::vector<Eigen::Vector3d> front = frontVertices();
  ASSERT_GT(front.size(), 30u);
  auto darkAtVertices = [&](const QImage& image) {
    int dark = 0;
    for (const Eigen::Vector3d& x : front) {
      const QPoint p = test::projectToImage(viewport(), x, image);
      // A vertex lies on its edges' lines: some pixel next to it is drawn dark.
      bool near = false;
      for (int dy = -1; dy <= 1 && !near; ++dy)
        for (int dx = -1; dx <= 1 && !near; ++dx)
          near = image.pixelColor(p + QPoint(dx, dy)).value() < 90;
      dark += near;
    }
    return dark;
  };
  EXPECT_EQ(darkAtVertices(viewport().grabViewport()), 0);
  actions().wireframeAction()->trigger();
  EXPECT_TRUE(window_.meshPresenter().wireframeOverlay());
  const QImage wired = viewport().grabViewport();
  EXPECT_GE(darkAtVertices(wired), static_cast<int>(front.size()) * 9 / 10);
  EXPECT_TRUE(QSettings().value(QStringLiteral("view/wireframeOverlay")).toBool());

  // A new window reads the choices back.
  MainWindow second;
  EXPECT_EQ(second.findChild<ViewActions*>("viewActions")->meshMode(),
            ViewActions::MeshMode::Opaque);
  EXPECT_TRUE(second.findChild<ViewActions*>("viewActions")->wireframeAction()->isChecked());
  EXPECT_TRUE(second.meshPresenter().wireframeOverlay());

  // Hidden hides the overlay with the surface.
  actions().setMeshMode(ViewActions::MeshMode::Hidden);
  EXPECT_FALSE(window_.meshPresenter().wireframeActor()->GetVisibility());
}

TEST_F(ViewActionsTest, FlatShadingGivesEachTriangleOneShade) {
  openSpheres();
  actions().setMeshMode(ViewActions::MeshMode::Opaque);
  const Points& vertices = sequence_.frames[0].vertices;
  const Triangles& triangles = sequence_.frames[0].triangles;
  // Per front-facing triangle: the colour spread over three interior points.
  auto variedTriangles = [&](const QImage& image, int& counted) {
    int varied = 0;
    counted = 0;
    for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
      const Eigen::Vector3d a = vertices.row(triangles(t, 0)).transpose().cast<double>();
      const Eigen::Vector3d b = vertices.row(triangles(t, 1)).transpose().cast<double>();
      const Eigen::Vector3d c = vertices.row(triangles(t, 2)).transpose().cast<double>();
      const Eigen::Vector3d middle = (a + b + c) / 3.0;
      if (middle.normalized().dot((eye() - middle).normalized()) < 0.3) continue;
      const QPoint pa = test::projectToImage(viewport(), 0.6 * a + 0.2 * b + 0.2 * c, image);
      const QPoint pb = test::projectToImage(viewport(), 0.2 * a + 0.6 * b + 0.2 * c, image);
      const QPoint pc = test::projectToImage(viewport(), 0.2 * a + 0.2 * b + 0.6 * c, image);
      // Too small on screen to sample its inside apart from its edges.
      if ((pa - pb).manhattanLength() < 6 || (pb - pc).manhattanLength() < 6 ||
          (pa - pc).manhattanLength() < 6)
        continue;
      ++counted;
      const QColor ca = image.pixelColor(pa), cb = image.pixelColor(pb), cc = image.pixelColor(pc);
      if (test::differs(ca, cb, 3) || test::differs(cb, cc, 3) || test::differs(ca, cc, 3))
        ++varied;
    }
    return varied;
  };
  int counted = 0;
  const int smoothVaried = variedTriangles(viewport().grabViewport(), counted);
  ASSERT_GT(counted, 40);
  EXPECT_GT(smoothVaried, counted / 2) << "smooth shading varies across a triangle";
  actions().flatShadingAction()->trigger();
  EXPECT_EQ(window_.meshPresenter().shading(), MeshPresenter::Shading::Flat);
  const int flatVaried = variedTriangles(viewport().grabViewport(), counted);
  EXPECT_LE(flatVaried, counted / 20) << flatVaried << " of " << counted;
  EXPECT_TRUE(QSettings().value(QStringLiteral("view/flatShading")).toBool());
}

TEST_F(ViewActionsTest, StandardViewShortcutsPutTheCameraOnTheAxis) {
  openSpheres();
  window_.activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(&window_));
  vtkCamera* camera = viewport().renderer()->GetActiveCamera();
  auto towardsCamera = [&] {
    double position[3], focal[3];
    camera->GetPosition(position);
    camera->GetFocalPoint(focal);
    return Eigen::Vector3d(position[0] - focal[0], position[1] - focal[1], position[2] - focal[2])
        .normalized();
  };
  const struct {
    Qt::Key key;
    Qt::KeyboardModifiers modifiers;
    Eigen::Vector3d direction;
  } cases[] = {
      {Qt::Key_3, Qt::NoModifier, {1, 0, 0}},       {Qt::Key_7, Qt::NoModifier, {0, 1, 0}},
      {Qt::Key_1, Qt::NoModifier, {0, 0, 1}},       {Qt::Key_1, Qt::ControlModifier, {0, 0, -1}},
      {Qt::Key_3, Qt::ControlModifier, {-1, 0, 0}}, {Qt::Key_7, Qt::ControlModifier, {0, -1, 0}}};
  for (const auto& c : cases) {
    QTest::keyClick(&window_, c.key, c.modifiers);
    EXPECT_LT((towardsCamera() - c.direction).norm(), 1e-9)
        << "key " << c.key << " modifiers " << c.modifiers;
  }
  // The view still frames the mesh: its center projects inside.
  const QImage image = viewport().grabViewport();
  EXPECT_TRUE(image.rect().contains(test::projectToImage(viewport(), {0, 0, 0}, image)));
}

// The wave clip raises the right hand above the head: fitting the first frame crops it, so
// "frame all" must include every frame. Every vertex of every frame projects inside.
TEST_F(ViewActionsTest, FrameAllKeepsTheWavingHandInView) {
  synth::SynthOptions options;
  options.clip = synth::Clip::Wave;
  options.frames = 60;
  options.vertices = 2500;
  synth::writeSample(synth::synthesize(options), scratch_ / "wave", false);
  window_.resize(1280, 800);
  open(scratch_ / "wave");
  const auto sequence = window_.model().sequence();
  ASSERT_EQ(sequence->frameCount(), 60);

  auto outside = [&](const QImage& image) {
    int count = 0;
    for (const Frame& frame : sequence->frames)
      for (Eigen::Index v = 0; v < frame.vertices.rows(); ++v)
        if (!image.rect().contains(test::projectToImage(
                viewport(), frame.vertices.row(v).transpose().cast<double>(), image)))
          ++count;
    return count;
  };
  // The top of the raised hand, over all frames.
  Eigen::Index highestFrame = 0;
  float highest = -1e30f;
  for (int f = 0; f < sequence->frameCount(); ++f) {
    const float top = sequence->frames[f].vertices.col(1).maxCoeff();
    if (top > highest) highest = top, highestFrame = f;
  }
  const float firstTop = sequence->frames[0].vertices.col(1).maxCoeff();
  EXPECT_GT(highest, firstTop) << "the clip raises the hand above the first frame's top";

  actions().frameAllAction()->trigger();
  QImage image = viewport().grabViewport();
  EXPECT_EQ(outside(image), 0);
  // Framed, not lost in the distance: the body spans a good part of the picture height.
  const Frame& top = sequence->frames[static_cast<size_t>(highestFrame)];
  double low = 1e30, high = -1e30;
  for (Eigen::Index v = 0; v < top.vertices.rows(); ++v) {
    const QPoint p =
        test::projectToImage(viewport(), top.vertices.row(v).transpose().cast<double>(), image);
    low = std::min<double>(low, p.y());
    high = std::max<double>(high, p.y());
  }
  EXPECT_GT(high - low, image.height() * 0.4);
  const std::filesystem::path output = std::filesystem::path(TVM_BINARY_DIR) / "test-output";
  std::filesystem::create_directories(output);
  window_.grab().save(qpath(output / "view-frame-all-wave.png"));
}

}  // namespace
}  // namespace tvm

namespace tvm {
namespace {

// Every key the menus and toolbars name does what they say: no two actions share a key (Qt
// would then fire neither), plain R in the viewport picks the scale tool and leaves the
// camera (the viewport once reset the camera on R itself), and Ctrl+R resets the camera.
TEST_F(ViewActionsTest, ShortcutsAreTheOnesTheMenusName) {
  openSpheres();
  std::map<QString, QStringList> owners;
  for (QAction* action : window_.findChildren<QAction*>()) {
    for (const QKeySequence& key : action->shortcuts())
      owners[key.toString()] << action->text();
  }
  for (const auto& [key, names] : owners)
    EXPECT_EQ(names.size(), 1) << key.toStdString() << ": " << names.join(", ").toStdString();

  window_.activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(&window_));
  viewport().setFocus();
  vtkCamera* camera = viewport().renderer()->GetActiveCamera();
  auto position = [&] {
    double p[3];
    camera->GetPosition(p);
    return Eigen::Vector3d(p[0], p[1], p[2]);
  };
  // The open fits the whole sequence; Ctrl+R the current frame: that is the reference.
  QTest::keyClick(&viewport(), Qt::Key_R, Qt::ControlModifier);
  const Eigen::Vector3d fitted = position();
  camera->Dolly(2.0);  // the user zoomed in
  const Eigen::Vector3d zoomed = position();
  ASSERT_GT((zoomed - fitted).norm(), 1e-6);

  QTest::keyClick(&viewport(), Qt::Key_R);
  EXPECT_EQ(window_.editController().input().tool(), EditTool::Scale);
  EXPECT_LT((position() - zoomed).norm(), 1e-12) << "R must not move the camera";

  QTest::keyClick(&viewport(), Qt::Key_R, Qt::ControlModifier);
  EXPECT_LT((position() - fitted).norm(), 1e-6 * fitted.norm()) << "Ctrl+R fits the camera";
  EXPECT_EQ(window_.editController().input().tool(), EditTool::Scale);
}

}  // namespace
}  // namespace tvm
