// The sample generator at the README's size: 120 frames of ~10k vertices with 1000 tracked
// centers (budget: 20 s on 2 cores, generation and writing). The baseline, measured in the
// same run, is the naive way: the body's signed distance on every node of every frame's
// full grid (what the narrow-band sampling avoids), without iso-surfacing or centers.
#include <benchmark/benchmark.h>
#include <tbb/parallel_for.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <thread>

#include "synth/humanoid_generator.h"

namespace fs = std::filesystem;

namespace {

constexpr int kFrames = 120;
constexpr int kVertices = 10000;
constexpr int kCenters = 1000;

std::map<std::string, double> seconds;  // wall time per iteration, for the summary

tvm::synth::SynthOptions options(int centers) {
  tvm::synth::SynthOptions o;
  o.clip = tvm::synth::Clip::Walk;
  o.frames = kFrames;
  o.vertices = kVertices;
  o.centers = centers;
  return o;
}

template <class F>
void timed(benchmark::State& state, const std::string& name, F&& work) {
  double wall = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    work();
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  seconds[name] = wall / static_cast<double>(state.iterations());
}

void BM_SynthSurfaces(benchmark::State& state) {
  timed(state, "surfaces", [] { benchmark::DoNotOptimize(tvm::synth::synthesize(options(0))); });
}

void BM_SynthSurfacesAndCenters(benchmark::State& state) {
  timed(state, "surfaces+centers",
        [] { benchmark::DoNotOptimize(tvm::synth::synthesize(options(kCenters))); });
}

void BM_SynthWrite(benchmark::State& state) {
  const tvm::synth::SynthSample sample = tvm::synth::synthesize(options(kCenters));
  const fs::path folder =
      fs::temp_directory_path() / ("tvm_bench_synth_" + std::to_string(::getpid()));
  timed(state, "write", [&] { tvm::synth::writeSample(sample, folder, true); });
  fs::remove_all(folder);
}

void BM_BaselineDenseSdf(benchmark::State& state) {
  auto body = std::make_shared<const tvm::synth::Humanoid>();
  const tvm::synth::GroundTruth truth(
      body, tvm::synth::clipPoses(*body, tvm::synth::Clip::Walk, kFrames));
  const float h = tvm::synth::spacingForVertices(truth, kVertices);
  timed(state, "baseline", [&] {
    tbb::parallel_for(0, kFrames, [&](int f) {
      const tvm::synth::PosedHumanoid& posed = truth.posed(f);
      Eigen::Vector3f lo, hi;
      posed.bounds(lo, hi);
      float sum = 0;
      for (float z = lo.z(); z <= hi.z(); z += h)
        for (float y = lo.y(); y <= hi.y(); y += h)
          for (float x = lo.x(); x <= hi.x(); x += h)
            sum += posed.signedDistance({x, y, z});
      benchmark::DoNotOptimize(sum);
    });
  });
}

BENCHMARK(BM_BaselineDenseSdf)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_SynthSurfaces)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
BENCHMARK(BM_SynthSurfacesAndCenters)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
BENCHMARK(BM_SynthWrite)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::printf("\nSample generator, %d frames x ~%d vertices, %d centers (%u hardware threads):\n",
              kFrames, kVertices, kCenters, std::thread::hardware_concurrency());
  for (const auto& [name, s] : seconds)
    std::printf("  %-18s %7.2f s\n", name.c_str(), s);
  if (seconds.count("surfaces") && seconds.count("baseline"))
    std::printf("  surfaces / dense-SDF baseline: %.2f\n",
                seconds["surfaces"] / seconds["baseline"]);
  if (seconds.count("surfaces+centers") && seconds.count("write"))
    std::printf("  generate + write: %.2f s (budget 20 s on 2 cores)\n",
                seconds["surfaces+centers"] + seconds["write"]);
  return 0;
}
