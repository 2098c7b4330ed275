// The viewer on the project's own sample (`tvm synth`: a walking humanoid, every frame
// iso-surfaced on its own, with tracked centers): the mesh and the centers are drawn where
// they project. (Playback speed: `tvm-studio --measure`, performance_probe.h.)
#include <gtest/gtest.h>

#include <vtkCamera.h>
#include <vtkRenderer.h>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTest>
#include <cstdio>

#include "app/gui/main_window.h"
#include "support/test_paths.h"
#include "synth/humanoid_generator.h"
#include "widgets/centers_presenter.h"
#include "widgets/pixel_checks.h"
#include "widgets/vtk_viewport.h"

namespace tvm {
namespace {

QString qpath(const std::filesystem::path& path) {
  return QString::fromStdString(path.string());
}

class SynthSampleView : public ::testing::Test {
 protected:
  void SetUp() override {
    window_.setErrorReporter(
        [this](const QString&, const QString& message) { errors_ << message; });
  }

  void open(const synth::SynthOptions& options, QSize size) {
    const synth::SynthSample sample = synth::synthesize(options);
    const std::filesystem::path folder = scratch_ / "walk";
    synth::writeSample(sample, folder, false);
    window_.resize(size);
    window_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window_));
    QSignalSpy loaded(&window_, &MainWindow::sequenceLoaded);
    ASSERT_TRUE(window_.openFolder(qpath(folder)));
    ASSERT_TRUE(loaded.wait(60000)) << errors_.join("; ").toStdString();
    ASSERT_TRUE(errors_.isEmpty()) << errors_.join("; ").toStdString();
  }

  test::ScratchDir scratch_;
  MainWindow window_;
  QStringList errors_;
};

TEST_F(SynthSampleView, DrawsTheSamplesMeshAndCenters) {
  synth::SynthOptions options;
  options.frames = 3;
  options.vertices = 4000;
  options.centers = 300;
  open(options, QSize(1100, 800));
  const auto sequence = window_.model().sequence();
  ASSERT_NE(sequence, nullptr);
  ASSERT_TRUE(sequence->hasCenters());
  QTest::qWait(50);  // let the status bar lay out
  const std::filesystem::path output = std::filesystem::path(TVM_BINARY_DIR) / "test-output";
  std::filesystem::create_directories(output);
  window_.grab().save(qpath(output / "viewer.png"));

  VtkViewport& viewport = *window_.viewport();
  const QColor background = test::backgroundColor(viewport);

  // Opaque mesh: a surface vertex projects onto the surface (on a silhouette, within a pixel
  // of it); a rare vertex on a sub-pixel sliver may still miss.
  window_.model().setMeshOpacity(1.0);
  QImage image = viewport.grabViewport();
  const Points& vertices = sequence->frames[0].vertices;
  int onMesh = 0;
  for (Eigen::Index v = 0; v < vertices.rows(); ++v) {
    const QPoint p =
        test::projectToImage(viewport, vertices.row(v).transpose().cast<double>(), image);
    ASSERT_TRUE(image.rect().contains(p)) << "the camera does not frame the sample";
    if (test::nearForeground(image, p, background)) ++onMesh;
  }
  EXPECT_GE(onMesh, vertices.rows() * 995 / 1000) << onMesh << " of " << vertices.rows();

  // Hidden mesh: every center's pixel has the centers' hue (a center hidden behind another
  // is covered by a sphere of the same colour).
  window_.model().setMeshOpacity(0.0);
  const Points& centers = *sequence->frames[0].centers;
  const QColor expected = window_.centersPresenter().color();
  for (const auto style : {CentersPresenter::Style::Glyphs, CentersPresenter::Style::Sprites}) {
    window_.centersPresenter().setStyle(style);
    image = viewport.grabViewport();
    int coloured = 0;
    for (Eigen::Index k = 0; k < centers.rows(); ++k) {
      const QPoint p =
          test::projectToImage(viewport, centers.row(k).transpose().cast<double>(), image);
      if (image.rect().contains(p) && test::sameHue(image.pixelColor(p), expected)) ++coloured;
    }
    EXPECT_EQ(coloured, centers.rows())
        << (style == CentersPresenter::Style::Glyphs ? "glyphs" : "sprites");
    window_.model().setMeshOpacity(0.55);
    window_.grab().save(
        qpath(output / (style == CentersPresenter::Style::Glyphs ? "viewer-glyphs.png"
                                                                 : "viewer-sprites.png")));
    window_.model().setMeshOpacity(0.0);
  }
}

}  // namespace
}  // namespace tvm
