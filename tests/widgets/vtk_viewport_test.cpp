// The Qt 6 ↔ VTK bridge renders into Qt's framebuffer: a red sphere on a black background
// shows up at its projected center and nowhere near the corners.
#include <gtest/gtest.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <QApplication>
#include <QTest>
#include <QWheelEvent>

#include "widgets/pixel_checks.h"
#include "widgets/vtk_viewport.h"

namespace tvm {
namespace {

TEST(VtkViewport, RendersAnActorIntoQtsFramebuffer) {
  VtkViewport viewport;
  viewport.resize(320, 240);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(1.0, 2.0, 3.0);
  sphere->SetRadius(0.5);
  sphere->SetThetaResolution(32);
  sphere->SetPhiResolution(16);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(1.0, 0.0, 0.0);
  viewport.renderer()->AddActor(actor);
  viewport.renderer()->SetBackground(0.0, 0.0, 0.0);
  viewport.resetCamera();
  viewport.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&viewport));

  const QImage image = viewport.grabViewport();
  ASSERT_EQ(image.width(), 320);
  ASSERT_EQ(image.height(), 240);

  const QPoint center = test::projectToImage(viewport, Eigen::Vector3d(1.0, 2.0, 3.0), image);
  const QColor atCenter = image.pixelColor(center);
  EXPECT_GT(atCenter.red(), 120) << "center pixel " << atCenter.name().toStdString();
  EXPECT_LT(atCenter.green(), 40);
  EXPECT_LT(atCenter.blue(), 40);
  for (const QPoint corner : {QPoint(1, 1), QPoint(318, 1), QPoint(1, 238), QPoint(318, 238)}) {
    EXPECT_EQ(image.pixelColor(corner), QColor(0, 0, 0)) << corner.x() << "," << corner.y();
  }
}

TEST(VtkViewport, OrbitDragMovesTheCamera) {
  VtkViewport viewport;
  viewport.resize(320, 240);
  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  viewport.renderer()->AddActor(actor);
  viewport.resetCamera();
  viewport.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&viewport));
  viewport.grabViewport();

  double before[3];
  viewport.renderer()->GetActiveCamera()->GetPosition(before);
  QTest::mousePress(&viewport, Qt::LeftButton, Qt::NoModifier, QPoint(160, 120));
  for (int x = 165; x <= 220; x += 5) {
    QTest::mouseMove(&viewport, QPoint(x, 120));
  }
  QTest::mouseRelease(&viewport, Qt::LeftButton, Qt::NoModifier, QPoint(220, 120));
  double after[3];
  viewport.renderer()->GetActiveCamera()->GetPosition(after);
  const double moved = std::hypot(after[0] - before[0], after[1] - before[1], after[2] - before[2]);
  EXPECT_GT(moved, 1e-3);
}

TEST(VtkViewport, WheelZoomsTowardsTheFocalPoint) {
  VtkViewport viewport;
  viewport.resize(320, 240);
  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  viewport.renderer()->AddActor(actor);
  viewport.resetCamera();
  viewport.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&viewport));
  viewport.grabViewport();
  const double before = viewport.renderer()->GetActiveCamera()->GetDistance();
  QWheelEvent wheel(QPointF(160, 120), viewport.mapToGlobal(QPointF(160, 120)), QPoint(),
                    QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(&viewport, &wheel);
  EXPECT_LT(viewport.renderer()->GetActiveCamera()->GetDistance(), before);
}

}  // namespace
}  // namespace tvm
