// Presenters with named quantities: a uniform colour by default, the colour map's colour
// once a quantity is shown, in both centers styles; a new frame keeps the camera.
#include <gtest/gtest.h>

#include <vtkCamera.h>
#include <vtkRenderer.h>
#include <QTest>

#include "widgets/centers_presenter.h"
#include "widgets/mesh_presenter.h"
#include "widgets/pixel_checks.h"
#include "widgets/sample_sequence.h"
#include "widgets/vtk_viewport.h"

namespace tvm {
namespace {

Points threeCenters() {
  Points centers(3, 3);
  centers << -1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f;
  return centers;
}

class PresentersTest : public ::testing::TestWithParam<CentersPresenter::Style> {
 protected:
  void SetUp() override {
    viewport_.resize(320, 240);
    viewport_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&viewport_));
  }
  VtkViewport viewport_;
};

TEST_P(PresentersTest, CentersShowTheirUniformColourThenTheActiveQuantity) {
  CentersPresenter centers(viewport_.renderer(), GetParam());
  const Points points = threeCenters();
  centers.setCenters(points);
  centers.setRadius(0.2);
  viewport_.resetCamera();
  EXPECT_DOUBLE_EQ(CentersPresenter::suggestedRadius(points), 0.25);

  auto hueAtCenters = [&](const QColor& expected) {
    const QImage image = viewport_.grabViewport();
    int matching = 0;
    for (Eigen::Index k = 0; k < points.rows(); ++k) {
      const QPoint p =
          test::projectToImage(viewport_, points.row(k).transpose().cast<double>(), image);
      if (test::sameHue(image.pixelColor(p), expected)) ++matching;
    }
    return matching;
  };
  EXPECT_EQ(hueAtCenters(centers.color()), 3);

  // All values at the top of a cool-warm map: the centers turn its warm end (red).
  centers.setQuantity("falloff", ScalarQuantity{{1.0f, 1.0f, 1.0f}, 0.0, 1.0, ColorMap::CoolWarm});
  centers.setActiveQuantity("falloff");
  EXPECT_EQ(centers.activeQuantity(), "falloff");
  EXPECT_EQ(hueAtCenters(QColor::fromRgbF(0.706f, 0.016f, 0.150f)), 3);

  // A new frame with the same K keeps the quantity; an unknown name shows the uniform colour.
  centers.setCenters(points);
  EXPECT_EQ(centers.activeQuantity(), "falloff");
  centers.setActiveQuantity("nothing");
  EXPECT_EQ(centers.activeQuantity(), "");
  EXPECT_EQ(hueAtCenters(centers.color()), 3);
}

INSTANTIATE_TEST_SUITE_P(BothStyles, PresentersTest,
                         ::testing::Values(CentersPresenter::Style::Glyphs,
                                           CentersPresenter::Style::Sprites));

TEST(MeshPresenter, ANewFrameReplacesTheMeshButNotTheCamera) {
  VtkViewport viewport;
  viewport.resize(320, 240);
  viewport.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&viewport));
  const Sequence sequence = test::makeSphereSequence({});
  MeshPresenter mesh(viewport.renderer());
  mesh.setMesh(sequence.frames[0].vertices, sequence.frames[0].triangles);
  EXPECT_EQ(mesh.vertexCount(), sequence.frames[0].vertices.rows());
  viewport.resetCamera();
  viewport.grabViewport();
  vtkCamera* camera = viewport.renderer()->GetActiveCamera();
  double before[3], after[3];
  camera->GetPosition(before);
  mesh.setMesh(sequence.frames[3].vertices, sequence.frames[3].triangles);
  viewport.grabViewport();
  camera->GetPosition(after);
  for (int i = 0; i < 3; ++i)
    EXPECT_DOUBLE_EQ(after[i], before[i]);

  // A per-vertex quantity colours the mesh through its map (all at the bottom of viridis:
  // dark purple).
  mesh.setOpacity(1.0);
  mesh.setQuantity("height",
                   ScalarQuantity{std::vector<float>(static_cast<size_t>(mesh.vertexCount()), 0.0f),
                                  0.0, 1.0, ColorMap::Viridis});
  mesh.setActiveQuantity("height");
  const QImage image = viewport.grabViewport();
  const QPoint center = test::projectToImage(viewport, Eigen::Vector3d(1.2, 0.0, 1.0), image);
  EXPECT_TRUE(test::sameHue(image.pixelColor(center), QColor::fromRgbF(0.267f, 0.005f, 0.329f), 25))
      << image.pixelColor(center).name().toStdString();
}

}  // namespace
}  // namespace tvm
