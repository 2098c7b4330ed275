// The mesh presenter shows a frame's file look in a real window: a textured quad shows the
// texture's colours where its quadrants project (the image's lower-left quadrant at texture
// coordinates (0, 0), as OBJ means them), a vertex on a UV seam becomes one point per side,
// two materials with two images are two textured parts, per-vertex colours colour the
// surface, and with the file look off, an active quantity, or an image that cannot be read,
// the surface looks as it always did.
#include <gtest/gtest.h>

#include <vtkActor.h>
#include <vtkMapper.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <QImage>
#include <QTest>

#include "pipeline/formats/file_bytes.h"
#include "pipeline/formats/obj_format.h"
#include "support/test_paths.h"
#include "widgets/mesh_presenter.h"
#include "widgets/pixel_checks.h"
#include "widgets/vtk_viewport.h"

namespace tvm {
namespace {

namespace fs = std::filesystem;

const QColor kRed(230, 20, 20), kGreen(20, 200, 20), kBlue(20, 40, 230), kYellow(230, 220, 20);

// A 64 × 64 image: top-left red, top-right green, bottom-left blue, bottom-right yellow.
void writeQuadrants(const fs::path& file) {
  QImage image(64, 64, QImage::Format_RGB32);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      image.setPixelColor(x, y, y < 32 ? (x < 32 ? kRed : kGreen) : (x < 32 ? kBlue : kYellow));
  ASSERT_TRUE(image.save(QString::fromStdString(file.string()), "PNG"));
}

class TexturedMeshTest : public ::testing::Test {
 protected:
  void SetUp() override {
    viewport_.resize(320, 320);
    viewport_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&viewport_));
    mesh_.setOpacity(1.0);
    mesh_.setTransparent(false);
  }

  // Writes `obj` and a library with `library` into the scratch folder and reads the OBJ back
  // as the loader does.
  MeshWithAttributes read(const std::string& obj, const std::string& library) {
    writeFileBytes(dir_ / "quad.mtl", library);
    writeFileBytes(dir_ / "quad.obj", obj);
    return readObjWithAttributes(dir_ / "quad.obj");
  }

  QColor pixelAt(double x, double y) {
    viewport_.resetCamera();
    const QImage image = viewport_.grabViewport();
    const QPoint p = test::projectToImage(viewport_, Eigen::Vector3d(x, y, 0), image);
    return image.pixelColor(p);
  }

  void expectHue(double x, double y, const QColor& expected) {
    const QColor seen = pixelAt(x, y);
    EXPECT_TRUE(test::sameHue(seen, expected, 20))
        << "at (" << x << ", " << y << "): " << seen.name().toStdString() << ", expected "
        << expected.name().toStdString();
  }

  test::ScratchDir dir_;
  VtkViewport viewport_;
  MeshPresenter mesh_{viewport_.renderer()};
};

constexpr const char* kQuad =
    "mtllib quad.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
    "vn 0 0 1\nusemtl quadrants\nf 1/1/1 2/2/1 3/3/1 4/4/1\n";

TEST_F(TexturedMeshTest, ATexturedQuadShowsTheTexturesColoursWhereTheyProject) {
  writeQuadrants(dir_ / "quadrants.png");
  const MeshWithAttributes m = read(kQuad, "newmtl quadrants\nKd 1 1 1\nmap_Kd quadrants.png\n");
  mesh_.setMesh(m.mesh.vertices, m.mesh.triangles, m.attributes);
  EXPECT_EQ(mesh_.look(), MeshPresenter::Look::Texture);
  EXPECT_EQ(mesh_.texturedPartCount(), 1);
  EXPECT_TRUE(mesh_.lookProblem().empty());
  expectHue(0.25, 0.25, kBlue);  // texture coordinates (0, 0) are the image's lower left
  expectHue(0.75, 0.25, kYellow);
  expectHue(0.25, 0.75, kRed);
  expectHue(0.75, 0.75, kGreen);

  // Off: the surface colour everywhere, as before textures.
  mesh_.setFileLook(false);
  EXPECT_EQ(mesh_.look(), MeshPresenter::Look::Surface);
  EXPECT_EQ(mesh_.texturedPartCount(), 0);
  const QColor plain = pixelAt(0.25, 0.25);
  EXPECT_FALSE(test::sameHue(plain, kBlue, 40)) << plain.name().toStdString();
  EXPECT_FALSE(test::sameHue(pixelAt(0.75, 0.75), kGreen, 40));
  mesh_.setFileLook(true);
  expectHue(0.75, 0.75, kGreen);

  // An active quantity shows over the texture.
  mesh_.setQuantity("q", ScalarQuantity{std::vector<float>(4, 0.0f), 0.0, 1.0, ColorMap::Viridis});
  mesh_.setActiveQuantity("q");
  EXPECT_EQ(mesh_.look(), MeshPresenter::Look::Quantity);
  expectHue(0.75, 0.25, QColor::fromRgbF(0.267f, 0.005f, 0.329f));
}

TEST_F(TexturedMeshTest, AVertexOnASeamIsOnePointPerSide) {
  // The quad's diagonal is a seam: the first triangle maps to the image's lower half, the
  // second to its upper half, so the diagonal's vertices 1 and 3 (0 and 2 from zero) have two
  // texture coordinates each.
  writeQuadrants(dir_ / "quadrants.png");
  const MeshWithAttributes m = read(
      "mtllib quad.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
      "vt 0 0\nvt 1 0\nvt 1 0.5\nvt 0 0.5\nvt 1 1\nvt 0 1\nusemtl quadrants\n"
      "f 1/1 2/2 3/3\nf 1/4 3/5 4/6\n",
      "newmtl quadrants\nmap_Kd quadrants.png\n");
  mesh_.setMesh(m.mesh.vertices, m.mesh.triangles, m.attributes);
  ASSERT_EQ(mesh_.texturedPartCount(), 1);
  vtkActorCollection* actors = viewport_.renderer()->GetActors();
  vtkIdType points = -1;
  actors->InitTraversal();
  while (vtkActor* actor = actors->GetNextActor())
    if (actor->GetTexture())
      points = vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput())->GetNumberOfPoints();
  EXPECT_EQ(points, 6);          // 4 vertices, the diagonal's two twice
  expectHue(0.8, 0.2, kYellow);  // first triangle, lower half of the image
  expectHue(0.2, 0.8, kRed);     // second triangle, upper half
}

TEST_F(TexturedMeshTest, TwoMaterialsWithTwoImagesAreTwoParts) {
  QImage red(4, 4, QImage::Format_RGB32), blue(4, 4, QImage::Format_RGB32);
  red.fill(kRed);
  blue.fill(kBlue);
  ASSERT_TRUE(red.save(QString::fromStdString((dir_ / "red.png").string())));
  ASSERT_TRUE(blue.save(QString::fromStdString((dir_ / "blue.jpg").string()), "JPEG", 100));
  const MeshWithAttributes m = read(
      "mtllib quad.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\nvt 0.5 0.5\n"
      "usemtl r\nf 1/1 2/1 3/1\nusemtl b\nf 1/1 3/1 4/1\nusemtl plain\nf 2 5 6\n",
      "newmtl r\nmap_Kd red.png\nnewmtl b\nmap_Kd blue.jpg\nnewmtl plain\nKd 1 0 0\n");
  mesh_.setMesh(m.mesh.vertices, m.mesh.triangles, m.attributes);
  EXPECT_EQ(mesh_.texturedPartCount(), 2);
  expectHue(0.8, 0.2, kRed);
  expectHue(0.2, 0.8, kBlue);
  // The material without an image keeps the surface colour.
  const QColor plain = pixelAt(1.7, 0.3);
  EXPECT_FALSE(test::sameHue(plain, kRed, 40) || test::sameHue(plain, kBlue, 40));
  EXPECT_TRUE(test::differs(plain, test::backgroundColor(viewport_)));
}

TEST_F(TexturedMeshTest, PerVertexColoursColourTheSurface) {
  Mesh quad;
  quad.vertices.resize(4, 3);
  quad.vertices << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  quad.triangles.resize(2, 3);
  quad.triangles << 0, 1, 2, 0, 2, 3;
  auto a = std::make_shared<SurfaceAttributes>();
  a->colors.type = VertexColors::Type::UInt8;
  a->colors.values = Eigen::MatrixXf::Zero(4, 3);
  a->colors.values.col(1).setConstant(200);  // green
  mesh_.setMesh(quad.vertices, quad.triangles, a);
  EXPECT_EQ(mesh_.look(), MeshPresenter::Look::Colors);
  expectHue(0.5, 0.5, kGreen);
  mesh_.setFileLook(false);
  EXPECT_FALSE(test::sameHue(pixelAt(0.5, 0.5), kGreen, 40));
}

TEST_F(TexturedMeshTest, AnImageThatCannotBeReadLeavesTheSurfaceColourAndSaysWhy) {
  const MeshWithAttributes m = read(kQuad, "newmtl quadrants\nmap_Kd missing.png\n");
  mesh_.setMesh(m.mesh.vertices, m.mesh.triangles, m.attributes);
  EXPECT_EQ(mesh_.look(), MeshPresenter::Look::Surface);
  EXPECT_NE(mesh_.lookProblem().find("missing.png could not be read"), std::string::npos)
      << mesh_.lookProblem();
  // A mesh without attributes shows as before and has nothing to report.
  mesh_.setMesh(m.mesh.vertices, m.mesh.triangles);
  EXPECT_EQ(mesh_.look(), MeshPresenter::Look::Surface);
  EXPECT_TRUE(mesh_.lookProblem().empty());
}

}  // namespace
}  // namespace tvm
