// VR mode's cost in the real workstation, through the test runtime (tests/xr_runtime: the real
// OpenXR loader, no compositor; its xrEndFrame waits for the GPU as a compositor does): the
// frame time for both eyes on the package's sample (the humanoid-wave recipe: `tvm synth
// --clip wave --frames 24 --vertices 2000 --centers 150 --seed 1`, made in memory), beside
// the desktop viewport's render of the same scene in the same run, with the ratio; and the
// time from a scripted trigger release to the committed sequence (the commit on the
// window's worker, the edited frames shown). Run it with a display (packaging/with-display.sh).
// TVM_BENCH_XR_EYE=WxH sets the per-eye image (default 960x1080).
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QStandardPaths>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/gui/edit_controller.h"
#include "app/gui/edit_input.h"
#include "app/gui/main_window.h"
#include "app/gui/vr_mode.h"
#include "synth/humanoid_generator.h"
#include "widgets/vtk_viewport.h"
#include "widgets/xr/xr_presenter.h"

namespace {

using tvm::EditController;
using tvm::EditJobs;

int eyeWidth = 960, eyeHeight = 1080;
constexpr int kGrabs = 5;        // scripted grabs, one release → commit sample each
constexpr int kFirstGrab = 150;  // the runtime frame of the first grab
constexpr int kGrabEvery = 60;   // frames between grabs
constexpr int kCenter = 75;      // the grabbed center (a torso one of the 150)

std::map<std::string, std::vector<double>> samples;  // seconds, by figure

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double cpuSeconds() {
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

// Runs the event loop until `done` holds (false after `ms`).
template <typename Done>
bool waitUntil(Done done, int ms = 120000) {
  QElapsedTimer clock;
  clock.start();
  while (!done()) {
    if (clock.elapsed() > ms) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
  }
  return true;
}

std::string number(float v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", v);
  return text;
}

struct Workstation {
  QTemporaryDir dir;
  std::unique_ptr<tvm::MainWindow> window;
  std::unique_ptr<tvm::VrMode> vr;
  int frames = 0;  // XR frames rendered (frameRendered)
  QElapsedTimer clock;
  double releasedAt = -1;  // seconds on `clock`
  std::vector<double> releaseToCommitted;
  std::vector<double> commitCompute, showing;  // the session's commit; showing its frames
  std::vector<double> framesBetween;           // XR frames finished between the two
  int framesAtRelease = 0;
  int desktopWidth = 0, desktopHeight = 0;

  Workstation() {
    clock.start();
    tvm::synth::SynthOptions o;
    o.clip = tvm::synth::Clip::Wave;
    o.frames = 24;
    o.vertices = 2000;
    o.centers = 150;
    o.seed = 1;
    tvm::synth::SynthSample sample = tvm::synth::synthesize(o);
    auto sequence = std::make_shared<tvm::Sequence>();
    sequence->name = "humanoid-wave";
    sequence->frames.resize(o.frames);
    for (int i = 0; i < o.frames; ++i) {
      sequence->frames[i].vertices = std::move(sample.meshes[i].vertices);
      sequence->frames[i].triangles = std::move(sample.meshes[i].triangles);
      sequence->frames[i].centers.emplace(std::move(sample.centers[i]));
    }
    window = std::make_unique<tvm::MainWindow>();
    window->resize(1280, 800);
    window->show();
    window->showSequence(sequence);
    window->waitUntilReady();
    window->editController().jobs().waitUntilPrepared();
    vr = std::make_unique<tvm::VrMode>(*window);
    EditController& edit = window->editController();
    QObject::connect(&edit.jobs(), &EditJobs::busyChanged, [this](bool busy) {
      if (busy && window->editController().jobs().running() == EditJobs::Job::Commit)
        releasedAt = clock.nsecsElapsed() * 1e-9, framesAtRelease = frames;
    });
    QObject::connect(&edit, &EditController::committed, [this] {
      if (releasedAt >= 0) {
        releaseToCommitted.push_back(clock.nsecsElapsed() * 1e-9 - releasedAt);
        commitCompute.push_back(window->editController().session()->lastCommitTimings().total());
        showing.push_back(window->editController().shown().lastShowSeconds());
        framesBetween.push_back(frames - framesAtRelease);
      }
      releasedAt = -1;
    });
    QObject::connect(&vr->presenter(), &tvm::XrPresenter::frameRendered, [this] { ++frames; });
    desktopWidth = window->viewport()->width();
    desktopHeight = window->viewport()->height();
  }

  // The head 2.5 m in front of the body (the scene unmoved in the room: the humanoid is in
  // metres), the right controller grabbing center kCenter kGrabs times, 4 cm each way.
  std::string script() const {
    const Eigen::Vector3f c = window->model().frame()->centers->row(kCenter).transpose();
    std::ostringstream s;
    s << "resolution " << eyeWidth << " " << eyeHeight << "\n";
    s << "pose head 0 0 1.2 2.5 0 0 0 1\n";
    const Eigen::Vector3f step(0.04f, 0.02f, 0.0f);
    Eigen::Vector3f at = c;
    for (int g = 0; g < kGrabs; ++g) {
      const int f = kFirstGrab + g * kGrabEvery;
      const Eigen::Vector3f to = g % 2 == 0 ? Eigen::Vector3f(c + step) : c;
      s << "pose right " << (g == 0 ? 0 : f) << " " << number(at.x()) << " " << number(at.y())
        << " " << number(at.z()) << " 0 0 0 1\n";
      s << "input right/trigger " << f + 2 << " 1\n";
      s << "pose right " << f + 4 << " " << number(to.x()) << " " << number(to.y()) << " "
        << number(to.z()) << " 0 0 0 1\n";
      s << "input right/trigger " << f + 8 << " 0\n";
      at = to;
    }
    return s.str();
  }

  bool startVr() {
    const std::string path = (dir.path() + "/script.txt").toStdString();
    std::ofstream(path) << script();
    setenv("XR_RUNTIME_JSON", TVM_XR_TEST_RUNTIME_JSON, 1);
    setenv("TVM_XR_TEST_SCRIPT", path.c_str(), 1);
    unsetenv("TVM_XR_TEST_OUTPUT");  // no read-back: only what a compositor would wait for
    if (!vr->setOn(true)) return false;
    vr->presenter().setSceneToRoom(tvm::Similarity{});
    return true;
  }
};

std::unique_ptr<Workstation> theWorkstation;  // made in main, gone before the application

Workstation& workstation() {
  return *theWorkstation;
}

void finishGl(tvm::VtkViewport& viewport) {
  viewport.makeCurrent();
  viewport.context()->functions()->glFinish();
  viewport.doneCurrent();
}

// The desktop viewport (VR off): a repaint of the same scene, until the GPU is done.
void BM_DesktopFrame(benchmark::State& state) {
  Workstation& w = workstation();
  tvm::VtkViewport& viewport = *w.window->viewport();
  for (auto _ : state) {
    int rendered = 0;
    const auto c =
        QObject::connect(&viewport, &tvm::VtkViewport::rendered, [&rendered] { ++rendered; });
    const double cpu = cpuSeconds();
    QElapsedTimer t;
    t.start();
    viewport.render();
    if (!waitUntil([&] { return rendered > 0; })) state.SkipWithError("no desktop render");
    finishGl(viewport);
    const double seconds = t.nsecsElapsed() * 1e-9;
    QObject::disconnect(c);
    state.SetIterationTime(seconds);
    samples["desktop"].push_back(seconds);
    samples["desktop cpu"].push_back(cpuSeconds() - cpu);
    samples["desktop vtk"].push_back(viewport.lastRenderMs() * 1e-3);
  }
}

// One XR frame: both eyes of the same renderer, submitted, the runtime waiting for the GPU.
void BM_XrFrame(benchmark::State& state) {
  Workstation& w = workstation();
  if (!w.vr->presenter().isActive() && !w.startVr()) {
    state.SkipWithError(w.vr->presenter().message().toStdString().c_str());
    return;
  }
  if (!waitUntil([&] { return w.frames >= 10; })) state.SkipWithError("no XR frames");
  for (auto _ : state) {
    const int before = w.frames;
    const double cpu = cpuSeconds();
    QElapsedTimer t;
    t.start();
    if (!waitUntil([&] { return w.frames > before; })) state.SkipWithError("no XR frame");
    const double seconds = t.nsecsElapsed() * 1e-9;
    state.SetIterationTime(seconds);
    samples["xr"].push_back(seconds);
    samples["xr cpu"].push_back(cpuSeconds() - cpu);
  }
}

// A scripted trigger release to the committed, shown sequence (EditController::committed).
void BM_ReleaseToCommitted(benchmark::State& state) {
  Workstation& w = workstation();
  if (!w.vr->presenter().isActive()) {
    state.SkipWithError("VR mode is off");
    return;
  }
  size_t next = 0;
  for (auto _ : state) {
    if (!waitUntil([&] { return w.releaseToCommitted.size() > next; })) {
      state.SkipWithError("no commit after a release");
      break;
    }
    state.SetIterationTime(w.releaseToCommitted[next]);
    samples["release"].push_back(w.releaseToCommitted[next]);
    ++next;
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (const char* eye = std::getenv("TVM_BENCH_XR_EYE"))
    std::sscanf(eye, "%dx%d", &eyeWidth, &eyeHeight);
  setenv("QT_QPA_PLATFORM", "xcb", 0);
  setenv("QT_XCB_GL_INTEGRATION", "xcb_glx", 0);
  QSurfaceFormat::setDefaultFormat(tvm::VtkViewport::defaultFormat());
  QApplication app(argc, argv);
  QStandardPaths::setTestModeEnabled(true);  // the window's settings and autosave go aside
  theWorkstation = std::make_unique<Workstation>();
  benchmark::RegisterBenchmark("DesktopFrame", BM_DesktopFrame)
      ->Iterations(40)
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("XrFrameBothEyes", BM_XrFrame)
      ->Iterations(60)
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("ReleaseToCommitted", BM_ReleaseToCommitted)
      ->Iterations(kGrabs)
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();

  Workstation& w = workstation();
  w.vr->setOn(false);
  waitUntil([&] { return !w.vr->presenter().isActive(); }, 10000);
  const double desktop = median(samples["desktop"]), xr = median(samples["xr"]);
  const double desktopPixels = 1e-6 * w.desktopWidth * w.desktopHeight;
  const double xrPixels = 2e-6 * eyeWidth * eyeHeight;
  std::printf(
      "\nmedians, wall time and in [] the process CPU time (all threads, llvmpipe's included)\n");
  std::printf(
      "desktop viewport %dx%d (%.2f MP): %7.2f ms [%6.2f ms], of which VTK's Render call %.2f "
      "ms (the rest: Qt's paint of the widget into the window)\n",
      w.desktopWidth, w.desktopHeight, desktopPixels, 1e3 * desktop,
      1e3 * median(samples["desktop cpu"]), 1e3 * median(samples["desktop vtk"]));
  std::printf("XR both eyes %dx%d each (%.2f MP): %7.2f ms [%6.2f ms]  (90 Hz: 11.1 ms)\n",
              eyeWidth, eyeHeight, xrPixels, 1e3 * xr, 1e3 * median(samples["xr cpu"]));
  const double desktopCpu = median(samples["desktop cpu"]), xrCpu = median(samples["xr cpu"]);
  if (desktop > 0 && desktopCpu > 0)
    std::printf(
        "ratio XR frame / desktop frame %.2fx wall, %.2fx CPU (wall time is unreliable on a "
        "machine shared with builds); per megapixel %.2fx wall\n",
        xr / desktop, xrCpu / desktopCpu, (xr / xrPixels) / (desktop / desktopPixels));
  std::printf(
      "trigger release -> committed sequence: %.1f ms (median of %zu); of which the session's "
      "commit (carry, spread, surface) %.1f ms and showing the edited frames %.1f ms, the rest "
      "what the GUI thread was drawing meanwhile (%.0f XR frame(s), the desktop's repaint)\n",
      1e3 * median(samples["release"]), samples["release"].size(), 1e3 * median(w.commitCompute),
      1e3 * median(w.showing), median(w.framesBetween));
  theWorkstation.reset();
  return 0;
}
