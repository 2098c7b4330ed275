#pragma once
// A real main window for the editing tests, with helpers to open a written sequence, find a
// center on screen and drive the viewport with mouse events as a user would.
#include <gtest/gtest.h>

#include <QImage>
#include <QMouseEvent>
#include <QPointF>
#include <QString>
#include <QStringList>
#include <filesystem>
#include <vector>

#include "app/gui/edit_controller.h"
#include "app/gui/edit_input.h"
#include "app/gui/main_window.h"
#include "support/test_paths.h"
#include "widgets/vtk_viewport.h"

namespace tvm::test {

QString qpath(const std::filesystem::path& path);
// build/test-output, for screenshots.
std::filesystem::path testOutput();
bool sameBits(const Points& a, const Points& b);
int differingPixels(const QImage& a, const QImage& b);

class EditingFixture : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;

  // Writes `sequence` as scratch/<name> and opens it, waiting until editing is ready.
  void open(const Sequence& sequence, const std::string& name = "spheres");
  // Opens `folder` in `window` and waits for the load and the editing session.
  static void openIn(MainWindow& window, const std::filesystem::path& folder);

  EditController& edit() { return window_.editController(); }
  VtkViewport& viewport() { return *window_.viewport(); }

  // The center nearest the camera in the current frame (in front, so nothing hides it).
  int frontCenter();
  // Where world point / center k of the current frame is on screen, in widget coordinates
  // (Qt's y down).
  QPointF screenPosition(const Eigen::Vector3d& world);
  QPointF screenPosition(int k);
  void sendMouse(QEvent::Type type, QPointF at, Qt::MouseButtons buttons,
                 Qt::MouseButton button = Qt::NoButton);
  // Press on `from`, move in `steps` to `to` (rendering each preview), release.
  void drag(QPointF from, QPointF to, int steps = 8);
  // Press on `points.front()`, move through the rest (rendering each), release on the last.
  void dragAlong(const std::vector<QPointF>& points);
  std::vector<Points> currentVertices();

  ScratchDir scratch_;
  std::filesystem::path folder_;
  MainWindow window_;
  QStringList errors_;
};

}  // namespace tvm::test
