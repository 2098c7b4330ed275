// VR mode end to end through the real loader and the test runtime, under the core
// validation layer: both eyes are drawn from the same renderer, each where its own
// (asymmetric) projection puts the mesh, the two differing by the eye distance; the desktop
// keeps its camera; the session goes down cleanly; with no runtime, a message and no harm.
#include <gtest/gtest.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <QImage>
#include <QSignalSpy>
#include <QTest>
#include <cmath>
#include <cstdlib>

#include "widgets/pixel_checks.h"
#include "widgets/vtk_viewport.h"
#include "widgets/xr/xr_presenter.h"
#include "widgets/xr/xr_test_environment.h"

namespace tvm {
namespace {

// Eyes 0.2 m apart (a wide head, so the disparity is many pixels), each with its own
// asymmetric FOV, the head at (0, 1.6, 0) looking along −z.
const char* const kScript = R"(resolution 160 120
eye_distance 0.2
fov 0 -0.90 0.70 0.75 -0.85
fov 1 -0.70 0.90 0.60 -0.95
pose head 0 0 1.6 0 0 0 0 1
)";
const double kFov[2][4] = {{-0.90, 0.70, 0.75, -0.85}, {-0.70, 0.90, 0.60, -0.95}};
const Eigen::Vector3d kSphereInRoom(0.15, 1.45, -1.5);

// Where a room point lands in eye `i`'s image (pixels, top row first), written out from the
// frustum's tangents: the independent reference for the presenter's projection.
Eigen::Vector2d expectedPixel(int i, const Eigen::Vector3d& room, int width, int height) {
  const Eigen::Vector3d eye(i == 0 ? -0.1 : 0.1, 1.6, 0);
  const Eigen::Vector3d d = room - eye;
  const double tx = d.x() / -d.z(), ty = d.y() / -d.z();
  const double l = std::tan(kFov[i][0]), r = std::tan(kFov[i][1]);
  const double u = std::tan(kFov[i][2]), b = std::tan(kFov[i][3]);
  return {(tx - l) / (r - l) * width, (u - ty) / (u - b) * height};
}

struct Scene {
  VtkViewport viewport;
  vtkNew<vtkActor> actor;
  Scene() {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(0.08);
    sphere->SetThetaResolution(32);
    sphere->SetPhiResolution(16);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(1, 0, 0);
    viewport.renderer()->AddActor(actor);
    viewport.renderer()->SetBackground(0, 0, 0);
    viewport.resize(320, 240);
    viewport.resetCamera();
    viewport.show();
  }
};

TEST(XrPresenter, BothEyesShowTheMeshWhereTheirProjectionsPutIt) {
  test::XrTestEnvironment environment(kScript);
  Scene scene;
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&scene.viewport));
  const QImage before = scene.viewport.grabViewport();
  double desktopCamera[3];
  scene.viewport.renderer()->GetActiveCamera()->GetPosition(desktopCamera);

  XrPresenter presenter(&scene.viewport);
  QSignalSpy ended(&presenter, &XrPresenter::ended);
  ASSERT_TRUE(presenter.start()) << presenter.message().toStdString();
  EXPECT_EQ(presenter.runtimeName(), QStringLiteral("TVM Studio test runtime"));
  Similarity place;  // the sphere (at the scene's origin) stands at kSphereInRoom
  place.translation = kSphereInRoom;
  presenter.setSceneToRoom(place);
  QTRY_VERIFY_WITH_TIMEOUT(presenter.framesRendered() >= 6, 20000);
  EXPECT_EQ(presenter.stateName(), QStringLiteral("FOCUSED"));
  EXPECT_TRUE(presenter.submitsDepth());  // the runtime offers XR_KHR_composition_layer_depth
  presenter.stop();
  QTRY_VERIFY_WITH_TIMEOUT(!presenter.isActive(), 10000);
  ASSERT_EQ(ended.count(), 1);
  EXPECT_FALSE(ended.at(0).at(0).toBool());  // not lost

  const std::vector<int> frames = environment.submittedFrames();
  ASSERT_GE(frames.size(), 6u);
  const int last = frames.back();
  Eigen::Vector2d seen[2];
  for (int i = 0; i < 2; ++i) {
    QImage eye(environment.eyeImage(last, i));
    ASSERT_FALSE(eye.isNull()) << environment.eyeImage(last, i).toStdString();
    ASSERT_EQ(eye.width(), 160);
    const auto centroid = test::foregroundCentroid(eye, QColor(0, 0, 0));
    ASSERT_TRUE(centroid) << "eye " << i << " shows nothing";
    seen[i] = *centroid;
    const Eigen::Vector2d expected = expectedPixel(i, kSphereInRoom, 160, 120);
    EXPECT_LT((seen[i] - expected).norm(), 1.5)
        << "eye " << i << " at " << seen[i].transpose() << ", expected " << expected.transpose();
    const QPoint at(int(expected.x()), int(expected.y()));
    const QColor middle = eye.pixelColor(at);
    EXPECT_TRUE(test::sameHue(middle, QColor(255, 0, 0))) << middle.name().toStdString();
    // The depth layer: the sphere's front at ~1.42 m, the background at the far plane.
    QImage depth(environment.eyeImage(last, i).replace(QStringLiteral(".ppm"),
                                                       QStringLiteral("_depth.pgm")));
    ASSERT_FALSE(depth.isNull());
    const double near = XrPresenter::kNear, far = XrPresenter::kFar, z = 1.5 - 0.08;
    const double expectedDepth = (far / (far - near)) * (1 - near / z);  // window depth 0 … 1
    EXPECT_NEAR(depth.pixelColor(at).redF(), expectedDepth, 2e-3);
    EXPECT_EQ(depth.pixelColor(QPoint(1, 1)).redF(), 1.0);
  }
  // The eyes differ by the eye distance: the left eye sees the sphere further right.
  const double disparity =
      expectedPixel(0, kSphereInRoom, 160, 120).x() - expectedPixel(1, kSphereInRoom, 160, 120).x();
  EXPECT_GT(disparity, 8);
  EXPECT_NEAR(seen[0].x() - seen[1].x(), disparity, 1.5);

  // The desktop kept its own camera and still draws the scene.
  double after[3];
  scene.viewport.renderer()->GetActiveCamera()->GetPosition(after);
  EXPECT_EQ(Eigen::Vector3d(after[0], after[1], after[2]),
            Eigen::Vector3d(desktopCamera[0], desktopCamera[1], desktopCamera[2]));
  EXPECT_EQ(scene.viewport.grabViewport(), before);
  EXPECT_EQ(environment.validationReport(), "");
}

TEST(XrPresenter, WithNoRuntimeItSaysWhichIsMissingAndTheDesktopGoesOn) {
  setenv("XR_RUNTIME_JSON", "/nonexistent/openxr/runtime.json", 1);
  Scene scene;
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&scene.viewport));
  XrPresenter presenter(&scene.viewport);
  EXPECT_FALSE(presenter.start());
  EXPECT_FALSE(presenter.isActive());
  const std::string message = presenter.message().toStdString();
  EXPECT_NE(message.find("/nonexistent/openxr/runtime.json"), std::string::npos) << message;
  EXPECT_NE(message.find("Monado"), std::string::npos) << message;
  EXPECT_NE(message.find("SteamVR"), std::string::npos) << message;
  EXPECT_NE(message.find("XR_RUNTIME_JSON"), std::string::npos) << message;
  // The desktop still renders.
  const QImage image = scene.viewport.grabViewport();
  EXPECT_TRUE(test::foregroundCentroid(image, QColor(0, 0, 0)).has_value());
  unsetenv("XR_RUNTIME_JSON");
}

}  // namespace
}  // namespace tvm
