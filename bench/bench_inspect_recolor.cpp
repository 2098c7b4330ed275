// The Inspect mode's colouring switch in the real workstation (issue 15 item 9: ≤ 50 ms):
// from choosing another metric to the viewport's finished repaint, beside a plain repaint of
// the same scene in the same run (the baseline: what any redraw costs), with the ratio. The
// sequence is the humanoid sample at QA's size (`tvm synth --clip walk --frames 250
// --vertices 10000 --centers 4000 --seed 1`, made in memory), measured once on a coarse grid
// (the switch does not depend on it). Run it with a display (packaging/with-display.sh).
#include <benchmark/benchmark.h>

#include <QAction>
#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QStandardPaths>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "app/gui/edit_controller.h"
#include "app/gui/inspect/inspect_scene.h"
#include "app/gui/inspect/inspect_workspace.h"
#include "app/gui/main_window.h"
#include "synth/humanoid_generator.h"
#include "widgets/vtk_viewport.h"

namespace {

std::map<std::string, std::vector<double>> samples;  // seconds, by figure

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double cpuSeconds() {
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

template <typename Done>
bool waitUntil(Done done, int ms = 600000) {
  QElapsedTimer clock;
  clock.start();
  while (!done()) {
    if (clock.elapsed() > ms) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
  }
  return true;
}

struct Workstation {
  QTemporaryDir dir;
  std::unique_ptr<tvm::MainWindow> window;
  tvm::InspectWorkspace* inspect = nullptr;
  int centers = 0;

  Workstation() {
    tvm::synth::SynthOptions o;
    o.frames = 250;
    o.vertices = 10000;
    o.centers = 4000;
    o.seed = 1;
    tvm::synth::SynthSample sample = tvm::synth::synthesize(o);
    auto sequence = std::make_shared<tvm::Sequence>();
    sequence->name = "humanoid-walk";
    sequence->frames.resize(o.frames);
    for (int i = 0; i < o.frames; ++i) {
      sequence->frames[i].vertices = std::move(sample.meshes[i].vertices);
      sequence->frames[i].triangles = std::move(sample.meshes[i].triangles);
      sequence->frames[i].centers.emplace(std::move(sample.centers[i]));
    }
    centers = o.centers;
    // The grid the metrics are measured on: tracking.json of the folder the sequence is shown
    // as coming from.
    std::ofstream(dir.path().toStdString() + "/tracking.json")
        << R"({"settings": {"voxelization": {"grid": 128, "inside_test": "auto",)"
        << R"( "sequence_voxel_size": true, "winding_beta": 2.0}}})";
    window = std::make_unique<tvm::MainWindow>();
    window->resize(1280, 800);
    window->show();
    window->showSequence(sequence, dir.path());
    window->waitUntilReady();
    // The surface binding runs in the background after a load: not during the measurement.
    window->editController().jobs().waitUntilPrepared();
    inspect = window->findChild<tvm::InspectWorkspace*>(QStringLiteral("inspectWorkspace"));
    inspect->setActive(true);
    waitUntil([this] { return inspect->measurement() != nullptr; });
  }
};

std::unique_ptr<Workstation> theWorkstation;

void finishGl(tvm::VtkViewport& viewport) {
  viewport.makeCurrent();
  viewport.context()->functions()->glFinish();
  viewport.doneCurrent();
}

// `change` then the viewport's repaint, until the GPU is done.
template <typename Change>
void measureRedraw(benchmark::State& state, const std::string& name, Change change) {
  tvm::VtkViewport& viewport = *theWorkstation->window->viewport();
  int step = 0;
  for (auto _ : state) {
    int rendered = 0;
    const auto c =
        QObject::connect(&viewport, &tvm::VtkViewport::rendered, [&rendered] { ++rendered; });
    const double cpu = cpuSeconds();
    QElapsedTimer t;
    t.start();
    change(step++);
    viewport.render();
    if (!waitUntil([&] { return rendered > 0; }, 20000)) state.SkipWithError("no render");
    finishGl(viewport);
    const double seconds = t.nsecsElapsed() * 1e-9;
    QObject::disconnect(c);
    state.SetIterationTime(seconds);
    samples[name].push_back(seconds);
    samples[name + " cpu"].push_back(cpuSeconds() - cpu);
  }
}

// Baseline: a repaint of the coloured centers, nothing changed.
void BM_Repaint(benchmark::State& state) {
  measureRedraw(state, "repaint", [](int) {});
}

// The colouring metric switched (cycling through the measured ones), then the repaint.
void BM_MetricSwitch(benchmark::State& state) {
  tvm::InspectWorkspace& inspect = *theWorkstation->inspect;
  const std::vector<tvm::CenterMetric> metrics = inspect.measurement()->table.available();
  measureRedraw(state, "switch", [&](int step) {
    inspect.setMetric(metrics[static_cast<size_t>(step) % metrics.size()]);
  });
}

// The viewport's part alone: another metric's values of the shown frame into the centers
// and the colour bar (what the switch does in 3D), then the repaint.
void BM_ViewportRecolor(benchmark::State& state) {
  tvm::InspectWorkspace& inspect = *theWorkstation->inspect;
  const tvm::CenterMetricsTable& table = inspect.measurement()->table;
  const std::vector<tvm::CenterMetric> metrics = table.available();
  const int frame = theWorkstation->window->currentFrame();
  measureRedraw(state, "recolor", [&](int step) {
    const tvm::CenterMetric m = metrics[static_cast<size_t>(step) % metrics.size()];
    inspect.scene().setColoring(table.frame(m, frame), inspect.coloring(), "metric");
  });
}

}  // namespace

int main(int argc, char** argv) {
  setenv("QT_QPA_PLATFORM", "xcb", 0);
  setenv("QT_XCB_GL_INTEGRATION", "xcb_glx", 0);
  QSurfaceFormat::setDefaultFormat(tvm::VtkViewport::defaultFormat());
  QApplication app(argc, argv);
  QStandardPaths::setTestModeEnabled(true);  // the caches and settings go aside
  theWorkstation = std::make_unique<Workstation>();
  if (!theWorkstation->inspect->measurement()) {
    std::fprintf(stderr, "the metrics were not measured\n");
    return 1;
  }
  benchmark::RegisterBenchmark("Repaint", BM_Repaint)
      ->Iterations(30)
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("MetricSwitch", BM_MetricSwitch)
      ->Iterations(30)
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("ViewportRecolor", BM_ViewportRecolor)
      ->Iterations(30)
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  const double repaint = median(samples["repaint"]), change = median(samples["switch"]);
  std::printf("\n%d centers, viewport %dx%d; medians, wall time and in [] the process CPU time\n",
              theWorkstation->centers, theWorkstation->window->viewport()->width(),
              theWorkstation->window->viewport()->height());
  std::printf("repaint (baseline)      %7.2f ms [%6.2f ms]\n", 1e3 * repaint,
              1e3 * median(samples["repaint cpu"]));
  std::printf(
      "metric switch + repaint %7.2f ms [%6.2f ms]  (target 50 ms; plots, histogram and "
      "outliers table included)\n",
      1e3 * change, 1e3 * median(samples["switch cpu"]));
  const double recolor = median(samples["recolor"]);
  std::printf("viewport recolour + repaint %7.2f ms [%6.2f ms]  (the centers and the bar only)\n",
              1e3 * recolor, 1e3 * median(samples["recolor cpu"]));
  if (repaint > 0) std::printf("ratio viewport recolour / repaint %.2fx\n", recolor / repaint);
  if (repaint > 0)
    std::printf("ratio switch / repaint %.2fx (the switch's own cost: %.2f ms)\n", change / repaint,
                1e3 * (change - repaint));
  theWorkstation.reset();
  return 0;
}
