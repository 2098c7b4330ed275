#include "app/gui/performance_probe.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>
#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QMouseEvent>
#include <QTimer>
#include <cmath>
#include <ctime>

#include "app/gui/edit_controller.h"
#include "app/gui/edit_input.h"
#include "app/gui/main_window.h"
#include "pipeline/model/error.h"
#include "widgets/centers_presenter.h"
#include "widgets/view_plane_drag.h"
#include "widgets/vtk_viewport.h"

namespace tvm {

namespace {

// Runs the event loop until `signal` of `sender` fires (or `timeoutMs` passes): false on
// timeout.
template <typename Sender, typename Signal>
bool waitFor(Sender* sender, Signal signal, int timeoutMs) {
  QEventLoop loop;
  bool fired = false;
  const auto connection = QObject::connect(sender, signal, &loop, [&] {
    fired = true;
    loop.quit();
  });
  QTimer::singleShot(timeoutMs, &loop, &QEventLoop::quit);
  loop.exec();
  QObject::disconnect(connection);
  return fired;
}

void require(bool ok, const char* what) {
  if (!ok) throw Error(std::string("measure: ") + what);
}

double msSince(const QElapsedTimer& clock, int count) {
  return clock.nsecsElapsed() / 1e6 / std::max(count, 1);
}

// CPU time of the whole process (all threads, llvmpipe's rasterizer threads included): on a
// machine shared with other jobs it moves less than wall time, so before/after comparisons
// under load use it.
double processCpuMs() {
  return 1000.0 * static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

// CPU time of the calling (GUI) thread: Qt's painting and window flushes, VTK's buffer
// updates and the driver's vertex work, without llvmpipe's rasterizer threads.
double threadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1000.0 * static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) / 1e6;
}

// One loop's figures, per frame.
struct LoopTimes {
  double wallMs = 0, renderMs = 0, cpuMs = 0, guiCpuMs = 0;
  double updateMs = 0;  // playback: model → presenters (CPU, GUI thread)
};

// Frame changes back to back, each drawn before the next (the fastest playback can go).
LoopTimes playback(MainWindow& window, int frames) {
  VtkViewport& viewport = *window.viewport();
  const int count = window.model().frameCount();
  window.model().setCurrentFrame(count - 1);
  require(waitFor(&viewport, &VtkViewport::rendered, 20000), "no render (warm-up)");
  LoopTimes t;
  qint64 updateNs = 0;
  const double cpu = processCpuMs(), guiCpu = threadCpuMs();
  QElapsedTimer clock;
  clock.start();
  for (int i = 0; i < frames; ++i) {
    QElapsedTimer update;
    update.start();
    window.model().setCurrentFrame(i % count);
    updateNs += update.nsecsElapsed();
    require(waitFor(&viewport, &VtkViewport::rendered, 20000), "no render (playback)");
    t.renderMs += viewport.lastRenderMs();
  }
  t.wallMs = msSince(clock, frames);
  t.cpuMs = (processCpuMs() - cpu) / frames;
  t.guiCpuMs = (threadCpuMs() - guiCpu) / frames;
  t.updateMs = updateNs / 1e6 / frames;
  t.renderMs /= frames;
  return t;
}

// The unchanged scene redrawn `count` times.
LoopTimes repaint(VtkViewport& viewport, int count) {
  LoopTimes t;
  const double cpu = processCpuMs(), guiCpu = threadCpuMs();
  QElapsedTimer clock;
  clock.start();
  for (int i = 0; i < count; ++i) {
    viewport.render();
    require(waitFor(&viewport, &VtkViewport::rendered, 20000), "no render (repaint)");
    t.renderMs += viewport.lastRenderMs();
  }
  t.wallMs = msSince(clock, count);
  t.cpuMs = (processCpuMs() - cpu) / count;
  t.guiCpuMs = (threadCpuMs() - guiCpu) / count;
  t.renderMs /= count;
  return t;
}

void sendMouse(VtkViewport& viewport, QEvent::Type type, QPointF at, Qt::MouseButtons buttons,
               Qt::MouseButton button = Qt::NoButton) {
  QMouseEvent event(type, at, viewport.mapToGlobal(at), button, buttons, Qt::NoModifier);
  QApplication::sendEvent(&viewport, &event);
}

// The center of the current frame nearest the camera: nothing in front of it.
int frontCenter(MainWindow& window) {
  double eye[3];
  window.viewport()->renderer()->GetActiveCamera()->GetPosition(eye);
  const Points& centers = *window.model().frame()->centers;
  const Eigen::RowVector3f e(static_cast<float>(eye[0]), static_cast<float>(eye[1]),
                             static_cast<float>(eye[2]));
  Eigen::Index best = 0;
  (centers.rowwise() - e).rowwise().squaredNorm().minCoeff(&best);
  return static_cast<int>(best);
}

// Opens the folder and waits until its editing session is ready and its surfaces bound: the
// figures are of the steady state, not of playback sharing the cores with that one-time job.
void openForMeasuring(MainWindow& window, const QString& folder, PerformanceFigures& f) {
  QString error;
  const auto failed = QObject::connect(&window, &MainWindow::loadFailed, &window,
                                       [&error](const QString& message) { error = message; });
  require(window.openFolder(folder), "no folder given");
  const bool loaded = waitFor(&window, &MainWindow::sequenceLoaded, 600000);
  QObject::disconnect(failed);
  if (!error.isEmpty()) throw Error(error.toStdString());
  require(loaded, "the folder did not load within 10 minutes");
  EditController& edit = window.editController();
  // The editing session may be prepared on the worker after the load.
  if (!edit.hasSession()) waitFor(&edit, &EditController::sessionChanged, 600000);
  require(edit.hasSession(), "no editing session");
  QElapsedTimer bindClock;
  bindClock.start();
  edit.jobs().waitUntilPrepared();
  f.bindWaitMs = msSince(bindClock, 1);
  const Sequence& sequence = *window.model().sequence();
  require(sequence.hasCenters(), "the sequence has no centers (track it first)");
  f.frames = sequence.frameCount();
  f.vertices = static_cast<int>(sequence.frames.front().vertices.rows());
  f.centers = sequence.centersPerFrame();
  QEventLoop settle;  // let the window lay out and draw before the first figures
  QTimer::singleShot(300, &settle, &QEventLoop::quit);
  settle.exec();
}

// Playback with the default display, an opaque mesh and the centers hidden, and the
// repaints of the unchanged scene and of nothing shown.
void measurePlayback(MainWindow& window, PerformanceFigures& f) {
  VtkViewport& viewport = *window.viewport();
  const int frames = std::max(100, f.frames);
  const double alpha = window.model().meshOpacity();
  const LoopTimes played = playback(window, frames);
  f.playbackMs = played.wallMs;
  f.frameUpdateMs = played.updateMs;
  f.playbackRenderMs = played.renderMs;
  f.playbackCpuMs = played.cpuMs;
  f.playbackGuiCpuMs = played.guiCpuMs;
  const LoopTimes repainted = repaint(viewport, 30);
  f.repaintMs = repainted.wallMs;
  f.renderMs = repainted.renderMs;
  f.repaintCpuMs = repainted.cpuMs;
  f.repaintGuiCpuMs = repainted.guiCpuMs;
  window.model().setMeshOpacity(1.0);
  f.playbackOpaqueMs = playback(window, frames).wallMs;
  window.model().setMeshOpacity(alpha);
  window.model().setCentersVisible(false);
  f.playbackNoCentersMs = playback(window, frames).wallMs;
  // Neither mesh nor centers: what every frame costs before anything is drawn (VTK's
  // clear and blit, Qt's compositing of the window).
  window.model().setMeshOpacity(0.0);
  f.emptyRepaintMs = repaint(viewport, 30).wallMs;
  window.model().setMeshOpacity(alpha);
  window.model().setCentersVisible(true);
}

// A drag on the front center of the middle frame, each move drawn before the next; the
// preview alone; the commit on release and its undo.
void measureDrag(MainWindow& window, PerformanceFigures& f) {
  VtkViewport& viewport = *window.viewport();
  EditController& edit = window.editController();
  window.model().setCurrentFrame(f.frames / 2);
  viewport.grabViewport();  // the camera's aspect is that of the last render
  const int center = frontCenter(window);
  const Eigen::Vector3d world =
      window.model().frame()->centers->row(center).transpose().cast<double>();
  const Eigen::Vector3d display = worldToDisplay(viewport.renderer(), world);
  const qreal ratio = viewport.devicePixelRatioF();
  const QPointF at(display.x() / ratio,
                   (std::lround(viewport.height() * ratio) - 1 - display.y()) / ratio);
  sendMouse(viewport, QEvent::MouseMove, at, Qt::NoButton);
  sendMouse(viewport, QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
  require(edit.input().isDragging(), "the press on the front center did not start a drag");
  const int moves = 60;
  QElapsedTimer clock;
  clock.start();
  for (int i = 1; i <= moves; ++i) {
    sendMouse(viewport, QEvent::MouseMove, at + QPointF(i, -0.5 * i), Qt::LeftButton);
    require(waitFor(&viewport, &VtkViewport::rendered, 20000), "no render (drag)");
  }
  f.dragUpdateMs = msSince(clock, moves);
  clock.restart();
  for (int i = 1; i <= moves; ++i)
    edit.input().dragTo(Eigen::Vector3f(0.001f * i, 0.0f, 0.0f));
  f.previewMs = msSince(clock, moves);
  clock.restart();
  sendMouse(viewport, QEvent::MouseButtonRelease, at + QPointF(moves, -0.5 * moves), Qt::NoButton,
            Qt::LeftButton);
  require(waitFor(&edit, &EditController::committed, 600000), "the commit did not finish");
  f.commitMs = msSince(clock, 1);
  clock.restart();
  edit.undo();
  f.undoMs = msSince(clock, 1);
}

void printFigures(const PerformanceFigures& f, QSize viewportPixels, QTextStream& out) {
  out << QStringLiteral("sequence: %1 frames, %2 vertices (frame 0), %3 centers; viewport %4x%5\n")
             .arg(f.frames)
             .arg(f.vertices)
             .arg(f.centers)
             .arg(viewportPixels.width())
             .arg(viewportPixels.height());
  auto line = [&](const QString& what, double ms) {
    out << QStringLiteral("%1 %2 ms  %3 /s  (%4x the repaint baseline)\n")
               .arg(what, -44)
               .arg(ms, 7, 'f', 2)
               .arg(1000.0 / ms, 6, 'f', 1)
               .arg(ms / f.repaintMs, 0, 'f', 2);
  };
  line(QStringLiteral("playback, translucent mesh + centers:"), f.playbackMs);
  line(QStringLiteral("playback, opaque mesh + centers:"), f.playbackOpaqueMs);
  line(QStringLiteral("playback, translucent mesh, centers hidden:"), f.playbackNoCentersMs);
  line(QStringLiteral("drag preview update (render included):"), f.dragUpdateMs);
  line(QStringLiteral("baseline: repaint of the unchanged scene:"), f.repaintMs);
  line(QStringLiteral("repaint with nothing shown (fixed cost):"), f.emptyRepaintMs);
  out << QStringLiteral(
             "  of which VTK render: playback %1 ms, repaint %2 ms; frame change CPU (model -> "
             "presenters) %3 ms; drag preview CPU %4 ms\n")
             .arg(f.playbackRenderMs, 0, 'f', 2)
             .arg(f.renderMs, 0, 'f', 2)
             .arg(f.frameUpdateMs, 0, 'f', 2)
             .arg(f.previewMs, 0, 'f', 2);
  out << QStringLiteral(
             "  process CPU time per frame (all threads; steadier than wall time on a busy "
             "machine): playback %1 ms, repaint %2 ms; of the GUI thread: playback %3 ms, "
             "repaint %4 ms\n")
             .arg(f.playbackCpuMs, 0, 'f', 2)
             .arg(f.repaintCpuMs, 0, 'f', 2)
             .arg(f.playbackGuiCpuMs, 0, 'f', 2)
             .arg(f.repaintGuiCpuMs, 0, 'f', 2);
  out << QStringLiteral("  (waited %1 ms for the background surface binding before measuring)\n")
             .arg(f.bindWaitMs, 0, 'f', 0);
  out << QStringLiteral("commit (release -> all %1 frames) %2 ms; undo %3 ms\n")
             .arg(f.frames)
             .arg(f.commitMs, 0, 'f', 0)
             .arg(f.undoMs, 0, 'f', 0);
  out.flush();
}

}  // namespace

PerformanceFigures measurePerformance(MainWindow& window, const QString& folder, QTextStream& out) {
  PerformanceFigures f;
  openForMeasuring(window, folder, f);
  measurePlayback(window, f);
  measureDrag(window, f);
  const VtkViewport& viewport = *window.viewport();
  printFigures(f, viewport.size() * viewport.devicePixelRatioF(), out);
  return f;
}

}  // namespace tvm
