// Volume tracking cost on the published `gears` sequence (when ../shared/data is there):
// seconds per frame by stage (voxelize, frame-0 Lloyd sampling, voxel-to-center assignment,
// Kabsch + update, affinities) at grid 256 / 1000 centers and grid 512 / 2000 centers. The
// baseline is the time to load the same frames, printed beside the tracking figures.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>

#include "pipeline/formats/sequence_loader.h"
#include "pipeline/track/tracker.h"

namespace {

const std::filesystem::path kGears = std::filesystem::path(TVM_SHARED_DATA) / "gears";
// Frames tracked per run (TVM_BENCH_TRACK_FRAMES overrides): enough for steady figures.
int frameCount() {
  const char* text = std::getenv("TVM_BENCH_TRACK_FRAMES");
  return text ? std::max(2, std::atoi(text)) : 11;
}

struct Figures {
  tvm::StageSeconds seconds;
  double wall = 0;
  int frames = 0;
  double iterations = 0;
};
std::map<std::string, Figures> figures;
double loadSecondsPerFrame = 0;

tvm::Sequence loadFrames() {
  const auto start = std::chrono::steady_clock::now();
  tvm::Sequence sequence = tvm::loadSequence(kGears);
  loadSecondsPerFrame =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() /
      sequence.frameCount();
  sequence.frames.resize(std::min<size_t>(sequence.frames.size(), frameCount()));
  return sequence;
}

void trackGears(benchmark::State& state) {
  if (!std::filesystem::exists(kGears)) {
    state.SkipWithError("shared data 'gears' not found beside the checkout");
    return;
  }
  static const tvm::Sequence gears = loadFrames();
  tvm::TrackingSettings settings;
  settings.voxelizer.resolution = static_cast<int>(state.range(0));
  settings.sampling.centers = static_cast<int>(state.range(1));
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const tvm::TrackingResult result = tvm::trackSequence(gears, settings);
    Figures& f = figures["grid " + std::to_string(state.range(0)) + ", " +
                         std::to_string(state.range(1)) + " centers"];
    f.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    f.seconds = result.seconds;
    f.frames = gears.frameCount();
    f.iterations = 0;
    for (size_t k = 1; k < result.frames.size(); ++k)
      f.iterations += result.frames[k].iterations / static_cast<double>(result.frames.size() - 1);
  }
}
BENCHMARK(trackGears)
    ->Args({256, 1000})
    ->Args({512, 2000})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::printf("\ngears, seconds per frame (load baseline %.3f s per frame)\n", loadSecondsPerFrame);
  std::printf("%-28s %8s %8s %8s %8s %8s %8s %6s\n", "run", "voxel", "sample", "assign", "kabsch",
              "affin", "total", "iters");
  for (const auto& [name, f] : figures) {
    const double n = f.frames;
    std::printf("%-28s %8.3f %8.3f %8.3f %8.3f %8.3f %8.3f %6.1f\n", name.c_str(),
                f.seconds.voxelize / n, f.seconds.sample / n, f.seconds.assign / n,
                f.seconds.kabsch / n, f.seconds.affinity / n, f.wall / n, f.iterations);
  }
  return 0;
}
