// The headset's progress bar carries its label in 3D letters: in both eyes the label's colour
// lies on the bar's left end, above its top by the gap and no taller than the letters (as the
// eye's frustum projects them), a longer label reaches further right, and an empty label or no
// bar shows none of it.
#include <gtest/gtest.h>

#include <vtkRenderer.h>
#include <QImage>
#include <QTest>
#include <cmath>

#include "widgets/vtk_viewport.h"
#include "widgets/xr/xr_eye_overlay.h"
#include "widgets/xr/xr_presenter.h"
#include "widgets/xr/xr_test_environment.h"

namespace tvm {
namespace {

// Symmetric eyes 0.064 m apart at a resolution where the letters are ~20 pixels tall.
const char* const kScript = R"(resolution 640 480
fov 0 -0.6 0.6 0.45 -0.45
fov 1 -0.6 0.6 0.45 -0.45
pose head 0 0 1.6 0 0 0 0 1
)";
constexpr double kTan = 0.6841368083514837;   // tan(0.6)
constexpr double kTanV = 0.4830550656165784;  // tan(0.45)

// A head-frame point (the head at (0, 1.6, 0) looking along −z) in eye i's image.
Eigen::Vector2d pixelOf(int i, const Eigen::Vector3d& head) {
  const Eigen::Vector3d d = head - Eigen::Vector3d(i == 0 ? -0.032 : 0.032, 0, 0);
  const double tx = d.x() / -d.z(), ty = d.y() / -d.z();
  return {(tx + kTan) / (2 * kTan) * 640, (kTanV - ty) / (2 * kTanV) * 480};
}

bool isLabel(const QColor& c) {  // kLabelColour, unlit: strong red and green, little blue
  return c.red() > 200 && c.green() > 150 && c.blue() < 90;
}

struct LabelPixels {
  int count = 0;
  int outside = 0;  // label-coloured pixels beyond the letters' box
  double rightmost = -1;
};

LabelPixels labelPixels(const QImage& eye, int i) {
  const double x0 = -XrEyeOverlay::kBarWidth / 2;
  const double base =
      -XrEyeOverlay::kBarBelow + XrEyeOverlay::kBarHeight / 2 + XrEyeOverlay::kLabelGap;
  const double z = -XrEyeOverlay::kBarAhead + 0.001;
  const Eigen::Vector2d topLeft = pixelOf(i, {x0, base + XrEyeOverlay::kLabelHeight * 1.05, z});
  const Eigen::Vector2d bottomLeft = pixelOf(i, {x0, base - XrEyeOverlay::kLabelHeight * 0.3, z});
  LabelPixels found;
  for (int y = 0; y < eye.height(); ++y)
    for (int x = 0; x < eye.width(); ++x) {
      if (!isLabel(eye.pixelColor(x, y))) continue;
      ++found.count;
      found.rightmost = std::max(found.rightmost, double(x));
      const bool inBox =
          x >= topLeft.x() - 1.5 && y >= topLeft.y() - 1.5 && y <= bottomLeft.y() + 1.5;
      if (!inBox) ++found.outside;
    }
  return found;
}

class XrProgressLabelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    viewport_.renderer()->SetBackground(0, 0, 0);
    viewport_.resize(320, 240);
    viewport_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&viewport_));
  }
  // Renders a few frames with the bar at `fraction` (none: hidden) and `label`; the last
  // submitted frame's eyes.
  std::array<QImage, 2> show(std::optional<double> fraction, const std::string& label) {
    test::XrTestEnvironment environment(kScript);
    XrPresenter presenter(&viewport_);
    EXPECT_TRUE(presenter.start()) << presenter.message().toStdString();
    presenter.overlay().setProgress(fraction);
    presenter.overlay().setProgressLabel(label);
    EXPECT_TRUE(QTest::qWaitFor([&] { return presenter.framesRendered() >= 4; }, 20000));
    presenter.stop();
    EXPECT_TRUE(QTest::qWaitFor([&] { return !presenter.isActive(); }, 10000));
    EXPECT_EQ(environment.validationReport(), "");
    const int last = environment.submittedFrames().back();
    return {QImage(environment.eyeImage(last, 0)), QImage(environment.eyeImage(last, 1))};
  }

  VtkViewport viewport_;
};

TEST_F(XrProgressLabelTest, TheLabelStandsOnTheBarsLeftEndInBothEyes) {
  const auto shortLabel = show(0.4, "Edit");
  const auto longLabel = show(0.4, "Editing 40 %");
  for (int i = 0; i < 2; ++i) {
    ASSERT_EQ(shortLabel[i].width(), 640);
    const LabelPixels a = labelPixels(shortLabel[i], i), b = labelPixels(longLabel[i], i);
    EXPECT_GT(a.count, 40) << "eye " << i;
    EXPECT_EQ(a.outside, 0) << "eye " << i;
    EXPECT_EQ(b.outside, 0) << "eye " << i;
    EXPECT_GT(b.count, a.count) << "eye " << i;
    EXPECT_GT(b.rightmost, a.rightmost + 20) << "eye " << i;
  }
  // The eyes see it shifted by the eye distance: the left eye further right.
  EXPECT_GT(labelPixels(longLabel[0], 0).rightmost, labelPixels(longLabel[1], 1).rightmost);
}

TEST_F(XrProgressLabelTest, NoLabelOrNoBarShowsNoLetters) {
  for (const auto& eyes : {show(0.4, ""), show(std::nullopt, "Editing 40 %")})
    for (int i = 0; i < 2; ++i)
      EXPECT_EQ(labelPixels(eyes[i], i).count, 0) << "eye " << i;
}

}  // namespace
}  // namespace tvm
