#include "app/gui/editing_fixture.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>
#include <QApplication>
#include <QSettings>
#include <QSignalSpy>
#include <QTest>
#include <cmath>
#include <cstring>

#include "app/gui/edit_autosave.h"
#include "widgets/pixel_checks.h"
#include "widgets/sample_sequence.h"
#include "widgets/view_plane_drag.h"

namespace tvm::test {

QString qpath(const std::filesystem::path& path) {
  return QString::fromStdString(path.string());
}

std::filesystem::path testOutput() {
  const std::filesystem::path folder = std::filesystem::path(TVM_BINARY_DIR) / "test-output";
  std::filesystem::create_directories(folder);
  return folder;
}

bool sameBits(const Points& a, const Points& b) {
  return a.rows() == b.rows() &&
         (a.size() == 0 || std::memcmp(a.data(), b.data(), sizeof(float) * a.size()) == 0);
}

int differingPixels(const QImage& a, const QImage& b) {
  int count = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      if (differs(a.pixelColor(x, y), b.pixelColor(x, y))) ++count;
  return count;
}

void EditingFixture::SetUp() {
  window_.setErrorReporter([this](const QString&, const QString& message) { errors_ << message; });
  window_.setUnsavedChangesHook([] { return MainWindow::UnsavedAnswer::Discard; });
  // No question pops up in a test: an autosave left by an earlier run is discarded.
  window_.findChild<EditAutosave*>("autosave")->setRecoveryHook([](const QString&, int) {
    return false;
  });
  window_.resize(1000, 700);
  window_.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window_));
}

void EditingFixture::TearDown() {
  // The window is destroyed without the close path, which keeps the autosave (as a crash
  // would); the scratch folder goes, so its autosave must too.
  if (!folder_.empty()) {
    removeAutosave(qpath(folder_));
    removeMask(qpath(folder_));
  }
  // The Paint dock's settings a test chose are not the next test's defaults.
  QSettings().remove(QStringLiteral("paint"));
  QSettings().remove(QStringLiteral("view/centerColoring"));
}

void EditingFixture::openIn(MainWindow& window, const std::filesystem::path& folder) {
  QSignalSpy loaded(&window, &MainWindow::sequenceLoaded);
  ASSERT_TRUE(window.openFolder(qpath(folder)));
  ASSERT_TRUE(loaded.wait(20000));
  window.editController().jobs().waitUntilPrepared();
  ASSERT_TRUE(window.editController().hasSession());
}

void EditingFixture::open(const Sequence& sequence, const std::string& name) {
  folder_ = scratch_ / name;
  writeSequenceFolder(sequence, folder_);
  openIn(window_, folder_);
  ASSERT_TRUE(errors_.isEmpty()) << errors_.join("; ").toStdString();
  window_.model().setMeshOpacity(0.3);
  window_.viewport()->grabViewport();  // the camera's aspect is the one of the last render
}

int EditingFixture::frontCenter() {
  double eye[3];
  viewport().renderer()->GetActiveCamera()->GetPosition(eye);
  const Points& centers = *window_.model().frame()->centers;
  int best = 0;
  double nearest = 1e300;
  for (int k = 0; k < centers.rows(); ++k) {
    const double d =
        (centers.row(k).transpose().cast<double>() - Eigen::Vector3d(eye[0], eye[1], eye[2]))
            .norm();
    if (d < nearest) nearest = d, best = k;
  }
  return best;
}

QPointF EditingFixture::screenPosition(const Eigen::Vector3d& world) {
  const Eigen::Vector3d display = worldToDisplay(viewport().renderer(), world);
  const qreal ratio = viewport().devicePixelRatioF();
  const int heightPixels = static_cast<int>(std::lround(viewport().height() * ratio));
  return {display.x() / ratio, (heightPixels - 1 - display.y()) / ratio};
}

QPointF EditingFixture::screenPosition(int k) {
  return screenPosition(window_.model().frame()->centers->row(k).transpose().cast<double>());
}

void EditingFixture::sendMouse(QEvent::Type type, QPointF at, Qt::MouseButtons buttons,
                               Qt::MouseButton button) {
  QMouseEvent event(type, at, viewport().mapToGlobal(at), button, buttons, Qt::NoModifier);
  QApplication::sendEvent(&viewport(), &event);
}

void EditingFixture::drag(QPointF from, QPointF to, int steps) {
  std::vector<QPointF> points;
  for (int i = 0; i <= steps; ++i)
    points.push_back(from + (to - from) * (double(i) / steps));
  dragAlong(points);
}

void EditingFixture::dragAlong(const std::vector<QPointF>& points) {
  sendMouse(QEvent::MouseButtonPress, points.front(), Qt::LeftButton, Qt::LeftButton);
  for (size_t i = 1; i < points.size(); ++i) {
    sendMouse(QEvent::MouseMove, points[i], Qt::LeftButton);
    viewport().grabViewport();
  }
  sendMouse(QEvent::MouseButtonRelease, points.back(), Qt::NoButton, Qt::LeftButton);
}

std::vector<Points> EditingFixture::currentVertices() {
  std::vector<Points> out;
  for (int f = 0; f < edit().session()->frameCount(); ++f)
    out.push_back(edit().session()->vertices(f));
  return out;
}

}  // namespace tvm::test
