// A textured capture in the workstation: the frame shows its texture where the texture's
// halves project, View > Mesh > "Texture and colours from the file" turns it off and on
// (remembered), an edit keeps the texture on the edited frames, and the saved folder — with
// its material and image copied along — opens textured again with every attribute kept.
#include <gtest/gtest.h>

#include <QAction>
#include <QBuffer>
#include <QImage>
#include <QSettings>
#include <QSignalSpy>

#include "app/gui/editing_fixture.h"
#include "app/gui/view_actions.h"
#include "pipeline/formats/sequence_loader.h"
#include "support/textured_sequence.h"
#include "widgets/mesh_presenter.h"
#include "widgets/pixel_checks.h"

namespace tvm {
namespace {

const QColor kRed(220, 30, 30), kBlue(30, 50, 220);

// The grid maps its left half to the image's lower half and its right half to the upper.
std::string halvesPng() {
  QImage image(32, 32, QImage::Format_RGB32);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x)
      image.setPixelColor(x, y, y < 16 ? kRed : kBlue);  // row 0 is the top
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  image.save(&buffer, "PNG");
  return bytes.toStdString();
}

class TexturedViewTest : public test::EditingFixture {
 protected:
  void TearDown() override {
    EditingFixture::TearDown();
    QSettings().remove(QStringLiteral("view/meshMode"));
    QSettings().remove(QStringLiteral("view/fileLook"));
  }

  // The hue seen where world point (x, y, 0) of the current frame projects.
  QColor seen(double x, double y) {
    const QImage image = viewport().grabViewport();
    return image.pixelColor(
        test::projectToImage(viewport(), Eigen::Vector3d(x + frameShift(), y, 0), image));
  }
  double frameShift() const { return window_.currentFrame() * 0.05; }

  void expectHalves(const char* when) {
    const QColor left = seen(0.15, 0.3), right = seen(0.85, 0.3);
    EXPECT_TRUE(test::sameHue(left, kBlue, 20)) << when << ": " << left.name().toStdString();
    EXPECT_TRUE(test::sameHue(right, kRed, 20)) << when << ": " << right.name().toStdString();
  }
};

TEST_F(TexturedViewTest, ACaptureShowsItsTextureTheViewTogglesItAndASavedEditKeepsIt) {
  const Sequence sequence = test::makeTexturedSequence({.frames = 3});
  folder_ = scratch_ / "capture";
  test::writeTexturedFolder(sequence, folder_, halvesPng());
  openIn(window_, folder_);
  ASSERT_TRUE(errors_.isEmpty()) << errors_.join("; ").toStdString();
  window_.findChild<ViewActions*>("viewActions")->setMeshMode(ViewActions::MeshMode::Opaque);
  window_.fitCamera(false);
  MeshPresenter& mesh = window_.meshPresenter();
  EXPECT_EQ(mesh.look(), MeshPresenter::Look::Texture);
  expectHalves("opened");

  QAction* toggle = window_.findChild<ViewActions*>("viewActions")->fileLookAction();
  ASSERT_TRUE(toggle->isChecked());
  toggle->trigger();
  EXPECT_EQ(mesh.look(), MeshPresenter::Look::Surface);
  EXPECT_FALSE(test::sameHue(seen(0.15, 0.3), kBlue, 30));
  EXPECT_FALSE(QSettings().value(QStringLiteral("view/fileLook")).toBool());
  toggle->trigger();
  EXPECT_EQ(mesh.look(), MeshPresenter::Look::Texture);

  // An edit near the middle: the edited frames stay textured.
  Stroke stroke;
  stroke.operation = TranslateCenter{4, Eigen::Vector3f(0.0f, 0.0f, 0.05f)};
  stroke.brush = edit().brushSettings().brush;
  stroke.brush.falloff = Falloff::gaussianRadius(0.2);
  QSignalSpy committed(&edit(), &EditController::committed);
  ASSERT_TRUE(edit().commit(stroke));
  ASSERT_TRUE(committed.wait(20000)) << errors_.join("; ").toStdString();
  EXPECT_EQ(mesh.look(), MeshPresenter::Look::Texture);
  expectHalves("edited");
  window_.model().setCurrentFrame(2);
  EXPECT_EQ(mesh.look(), MeshPresenter::Look::Texture);
  expectHalves("edited, frame 2");

  QSignalSpy saved(&edit(), &EditController::saved);
  const std::filesystem::path target = scratch_ / "saved";
  ASSERT_TRUE(window_.saveAs(target));
  ASSERT_TRUE(saved.wait(20000)) << errors_.join("; ").toStdString();
  EXPECT_TRUE(edit().document()->lastSaveWarnings().empty());
  EXPECT_TRUE(std::filesystem::exists(target / "meshes" / test::kTexturedImage));

  folder_ = target;
  openIn(window_, target);
  window_.fitCamera(false);
  EXPECT_EQ(mesh.look(), MeshPresenter::Look::Texture);
  expectHalves("saved and opened again");
  const Sequence back = loadSequence(target);
  for (int f = 0; f < back.frameCount(); ++f) {
    const SurfaceAttributes& a = *back.frames[f].surface;
    const SurfaceAttributes& b = *sequence.frames[f].surface;
    EXPECT_EQ(a.texCorners, b.texCorners);
    EXPECT_TRUE(a.texCoords == b.texCoords);
    EXPECT_EQ(a.materialLibraries, b.materialLibraries);
    EXPECT_EQ(a.comments, b.comments);
    EXPECT_EQ(a.statements.size(), b.statements.size());
  }
}

}  // namespace
}  // namespace tvm
