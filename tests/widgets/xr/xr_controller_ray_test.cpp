// The controllers in the eyes, through the real loader and the test runtime under the core
// validation layer: each eye shows the ray where the aim pose and that eye's own projection
// put it (points along the ray projected with the frustum's tangents, an independent
// reference), the controller model at its tip, and neither on the desktop; the progress bar
// floats below the line of sight when a fraction is set.
#include <gtest/gtest.h>

#include <vtkRenderer.h>
#include <QImage>
#include <QTest>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "widgets/pixel_checks.h"
#include "widgets/vtk_viewport.h"
#include "widgets/xr/xr_eye_overlay.h"
#include "widgets/xr/xr_presenter.h"
#include "widgets/xr/xr_test_environment.h"

namespace tvm {
namespace {

const double kFov[2][4] = {{-0.90, 0.70, 0.75, -0.85}, {-0.70, 0.90, 0.60, -0.95}};
const Eigen::Vector3d kHead(0, 1.6, 0);

// Where a room point lands in eye `i`'s image (pixels, top row first), the head looking
// along −z with the eyes 0.2 m apart: from the frustum's tangents.
Eigen::Vector2d expectedPixel(int i, const Eigen::Vector3d& room, int width, int height) {
  const Eigen::Vector3d eye = kHead + Eigen::Vector3d(i == 0 ? -0.1 : 0.1, 0, 0);
  const Eigen::Vector3d d = room - eye;
  const double tx = d.x() / -d.z(), ty = d.y() / -d.z();
  const double l = std::tan(kFov[i][0]), r = std::tan(kFov[i][1]);
  const double u = std::tan(kFov[i][2]), b = std::tan(kFov[i][3]);
  return {(tx - l) / (r - l) * width, (u - ty) / (u - b) * height};
}

bool isRay(const QColor& c) {
  return c.blue() > 120 && c.green() > 100 && c.red() < 60;
}

// Whether a ray-coloured pixel is within one pixel of `p`.
bool rayNear(const QImage& image, const Eigen::Vector2d& p) {
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const QPoint q(static_cast<int>(std::floor(p.x())) + dx,
                     static_cast<int>(std::floor(p.y())) + dy);
      if (image.rect().contains(q) && isRay(image.pixelColor(q))) return true;
    }
  return false;
}

std::string script(const Eigen::Vector3d& hand, const Eigen::Quaterniond& q) {
  std::ostringstream s;
  s << "resolution 160 120\neye_distance 0.2\n";
  for (int i = 0; i < 2; ++i)
    s << "fov " << i << " " << kFov[i][0] << " " << kFov[i][1] << " " << kFov[i][2] << " "
      << kFov[i][3] << "\n";
  s << "pose head 0 0 1.6 0 0 0 0 1\n";
  char line[200];
  std::snprintf(line, sizeof line, "pose right 0 %.9g %.9g %.9g %.9g %.9g %.9g %.9g\n", hand.x(),
                hand.y(), hand.z(), q.x(), q.y(), q.z(), q.w());
  return s.str() + line;
}

struct Empty {
  VtkViewport viewport;
  Empty() {
    viewport.renderer()->SetBackground(0, 0, 0);
    viewport.resize(200, 150);
    viewport.show();
  }
};

TEST(XrControllerRay, EachEyeShowsTheRayWhereTheAimPoseProjectsIt) {
  // The right hand low and to the right, aiming 30° left of ahead and 10° up.
  const Eigen::Vector3d hand(0.15, 1.35, -0.4);
  const Eigen::Quaterniond aim = Eigen::AngleAxisd(30 * M_PI / 180, Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(10 * M_PI / 180, Eigen::Vector3d::UnitX());
  test::XrTestEnvironment environment(script(hand, aim));
  Empty scene;
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&scene.viewport));
  XrPresenter presenter(&scene.viewport);
  ASSERT_TRUE(presenter.start()) << presenter.message().toStdString();
  presenter.overlay().setRayLength(Hand::Right, 1.0);
  QTRY_VERIFY_WITH_TIMEOUT(presenter.framesRendered() >= 4, 20000);
  const QImage desktop = scene.viewport.grabViewport();
  presenter.stop();
  QTRY_VERIFY_WITH_TIMEOUT(!presenter.isActive(), 10000);

  const int last = environment.submittedFrames().back();
  const Eigen::Vector3d direction = aim * Eigen::Vector3d(0, 0, -1);
  for (int i = 0; i < 2; ++i) {
    const QImage eye(environment.eyeImage(last, i));
    ASSERT_FALSE(eye.isNull());
    int checked = 0;
    for (double t = 0.15; t <= 1.0; t += 0.05) {
      const Eigen::Vector2d p = expectedPixel(i, hand + t * direction, 160, 120);
      if (p.x() < 1 || p.y() < 1 || p.x() > 158 || p.y() > 118) continue;
      ++checked;
      EXPECT_TRUE(rayNear(eye, p))
          << "eye " << i << ": no ray at " << p.transpose() << " (t " << t << ")";
    }
    EXPECT_GE(checked, 8) << "eye " << i;
    // Beyond the ray's end (1 m) nothing is drawn.
    const Eigen::Vector2d beyond = expectedPixel(i, hand + 1.3 * direction, 160, 120);
    if (eye.rect().contains(QPoint(int(beyond.x()), int(beyond.y())))) {
      EXPECT_FALSE(rayNear(eye, beyond)) << "eye " << i << ": the ray goes on past 1 m";
    }
    // The controller model at the tip: grey, lit, just behind the tip.
    const Eigen::Vector2d body =
        expectedPixel(i, hand + aim * Eigen::Vector3d(0, 0, 0.03), 160, 120);
    EXPECT_TRUE(test::nearForeground(eye, QPoint(int(body.x()), int(body.y())), QColor(0, 0, 0)))
        << "eye " << i << ": no controller at " << body.transpose();
  }
  // The desktop shows neither.
  EXPECT_FALSE(test::foregroundCentroid(desktop, QColor(0, 0, 0)).has_value());
  EXPECT_EQ(environment.validationReport(), "");
}

TEST(XrControllerRay, TheProgressBarFloatsBelowTheLineOfSight) {
  // The hand behind the head, its ray too: out of sight.
  test::XrTestEnvironment environment(script({0, 0.2, 2}, Eigen::Quaterniond::Identity()));
  Empty scene;
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&scene.viewport));
  XrPresenter presenter(&scene.viewport);
  presenter.overlay().setProgress(0.5);
  ASSERT_TRUE(presenter.start()) << presenter.message().toStdString();
  QTRY_VERIFY_WITH_TIMEOUT(presenter.framesRendered() >= 4, 20000);
  presenter.stop();
  QTRY_VERIFY_WITH_TIMEOUT(!presenter.isActive(), 10000);
  const int last = environment.submittedFrames().back();
  const double ahead = XrEyeOverlay::kBarAhead, below = XrEyeOverlay::kBarBelow;
  const double w = XrEyeOverlay::kBarWidth;
  // The swapchain may be sRGB: a shade, not the exact 8-bit value.
  auto green = [](const QColor& c) {
    return c.green() > 150 && c.green() > c.red() + 80 && c.green() > c.blue() + 80;
  };
  auto grey = [](const QColor& c) {
    return c.red() > 40 && std::abs(c.red() - c.green()) < 12 && std::abs(c.red() - c.blue()) < 12;
  };
  for (int i = 0; i < 2; ++i) {
    const QImage eye(environment.eyeImage(last, i));
    ASSERT_FALSE(eye.isNull());
    auto pixel = [&](double x) {
      const Eigen::Vector2d p =
          expectedPixel(i, kHead + Eigen::Vector3d(x, -below, -ahead), 160, 120);
      return eye.pixelColor(QPoint(int(p.x()), int(p.y())));
    };
    // Half full: green from the left end to the middle, the grey track after it.
    EXPECT_TRUE(green(pixel(-0.4 * w)))
        << "eye " << i << " " << pixel(-0.4 * w).name().toStdString();
    EXPECT_TRUE(green(pixel(-0.1 * w))) << "eye " << i;
    EXPECT_TRUE(grey(pixel(0.1 * w))) << "eye " << i << " " << pixel(0.1 * w).name().toStdString();
    EXPECT_TRUE(grey(pixel(0.4 * w))) << "eye " << i;
    EXPECT_EQ(pixel(0.7 * w), QColor(0, 0, 0)) << "eye " << i;
  }
  EXPECT_EQ(environment.validationReport(), "");
}

}  // namespace
}  // namespace tvm
