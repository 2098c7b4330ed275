// QA's per-center, per-frame metrics at the size (issue 15 item 9): 250 frames × 4000
// centers at grid 256, once the voxel grids are cached — budget 2 s on this machine's 2
// cores. The baseline, measured in the same run on the same grids, is the straightforward
// per-frame measurement (center_metrics_baseline.h: a k-d tree query per voxel, an SVD per
// neighbourhood, a full eigendecomposition for the PCA); the two tables are compared.
// The sequence is the generated walk with its ground-truth centers, jittered by 0.05 of the
// mean spacing (so the metrics have something to find). Also timed: voxelizing (the cost the
// cache saves), reading the voxel cache, writing and reading the metrics cache.
// TVM_BENCH_METRICS_FRAMES, _CENTERS, _GRID override the size; TVM_BENCH_METRICS_CACHE the
// voxel cache's path (default: in the temporary folder, kept between runs).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <thread>

#include "pipeline/quality/center_metrics.h"
#include "pipeline/quality/center_metrics_baseline.h"
#include "pipeline/quality/center_metrics_file.h"
#include "pipeline/track/affinity_graph.h"
#include "pipeline/track/voxel_grids_file.h"
#include "synth/humanoid_generator.h"

namespace fs = std::filesystem;

namespace {

int envInt(const char* name, int fallback) {
  const char* text = std::getenv(name);
  return text ? std::atoi(text) : fallback;
}

const int kFrames = envInt("TVM_BENCH_METRICS_FRAMES", 250);
const int kCenters = envInt("TVM_BENCH_METRICS_CENTERS", 4000);
const int kGrid = envInt("TVM_BENCH_METRICS_GRID", 256);

std::map<std::string, double> seconds, cpuSeconds;

// User + system time of the whole process (every thread): on a machine shared with other
// builds the wall time says how long one waited, this how much work it was.
double processCpu() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Data {
  tvm::Sequence sequence;
  std::vector<tvm::Points> centers;
  tvm::SequenceVoxels voxels;
  bool fromCache = false;

  Data() {
    tvm::synth::SynthOptions o;
    o.clip = tvm::synth::Clip::Walk;
    o.frames = kFrames;
    o.centers = kCenters;
    double t = now();
    const tvm::synth::SynthSample sample = tvm::synth::synthesize(o);
    seconds["generate"] = now() - t;
    const double jitter = 0.05 * tvm::meanCenterSpacing(sample.centers[0]);
    std::mt19937 random(7);
    std::normal_distribution<float> noise(0, static_cast<float>(jitter));
    for (int f = 0; f < kFrames; ++f) {
      tvm::Frame frame;
      frame.vertices = sample.meshes[f].vertices;
      frame.triangles = sample.meshes[f].triangles;
      tvm::Points c = sample.centers[f];
      for (Eigen::Index i = 0; i < c.rows(); ++i)
        for (int a = 0; a < 3; ++a)
          c(i, a) += noise(random);
      frame.centers = c;
      centers.push_back(c);
      sequence.frames.push_back(std::move(frame));
    }
    tvm::VoxelizerOptions v;
    v.resolution = kGrid;
    const char* path = std::getenv("TVM_BENCH_METRICS_CACHE");
    const fs::path cache =
        path ? fs::path(path)
             : fs::temp_directory_path() / ("tvm_bench_center_metrics_" + std::to_string(kFrames) +
                                            "_" + std::to_string(kGrid) + ".voxels");
    t = now();
    voxels = tvm::voxelizeSequenceCached(sequence, v, cache, {}, &fromCache);
    seconds[fromCache ? "voxel cache read" : "voxelize + write cache"] = now() - t;
    if (!fromCache) {  // the read a later open does
      t = now();
      voxels = *tvm::readVoxelGridsFile(cache, tvm::voxelizationKey(sequence, v));
      seconds["voxel cache read"] = now() - t;
    }
  }
};

Data& data() {
  static Data d;
  return d;
}

tvm::CenterMetricsTable fastTable, baselineTable;

void BM_CenterMetrics(benchmark::State& state) {
  Data& d = data();
  double wall = 0, cpu = 0;
  for (auto _ : state) {
    const double t = now(), c = processCpu();
    fastTable = tvm::measureCenterMetrics(d.centers, d.voxels.grids);
    wall += now() - t;
    cpu += processCpu() - c;
  }
  seconds["metrics"] = wall / static_cast<double>(state.iterations());
  cpuSeconds["metrics"] = cpu / static_cast<double>(state.iterations());
}

void BM_BaselinePerFrame(benchmark::State& state) {
  Data& d = data();
  double wall = 0, cpu = 0;
  for (auto _ : state) {
    const double t = now(), c = processCpu();
    baselineTable = tvm::measureCenterMetricsBaseline(d.centers, d.voxels.grids);
    wall += now() - t;
    cpu += processCpu() - c;
  }
  seconds["baseline"] = wall / static_cast<double>(state.iterations());
  cpuSeconds["baseline"] = cpu / static_cast<double>(state.iterations());
}

void BM_MetricsCache(benchmark::State& state) {
  Data& d = data();
  const fs::path file = fs::temp_directory_path() / "tvm_bench_center_metrics.table";
  const uint64_t key = tvm::centerMetricsKey(d.centers, tvm::voxelGridsKey(d.voxels.grids), {});
  double write = 0, read = 0;
  for (auto _ : state) {
    double t = now();
    tvm::writeCenterMetricsFile(file, key, fastTable);
    write += now() - t;
    t = now();
    benchmark::DoNotOptimize(tvm::readCenterMetricsFile(file, key));
    read += now() - t;
  }
  seconds["metrics cache write"] = write / static_cast<double>(state.iterations());
  seconds["metrics cache read"] = read / static_cast<double>(state.iterations());
  fs::remove(file);
}

BENCHMARK(BM_CenterMetrics)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK(BM_BaselinePerFrame)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_MetricsCache)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

// Cell counts by brute force, nearest by (float squared distance, index): the k-d tree's
// cells up to exact ties, which it breaks its own way.
std::vector<int32_t> bruteForceCounts(const tvm::VoxelGrid& grid, const tvm::Points& centers) {
  std::vector<int32_t> counts(static_cast<size_t>(centers.rows()), 0);
  const tvm::Points voxels = grid.occupiedCenters();
  for (Eigen::Index v = 0; v < voxels.rows(); ++v) {
    float best = INFINITY;
    Eigen::Index winner = 0;
    for (Eigen::Index c = 0; c < centers.rows(); ++c) {
      const float dx = voxels(v, 0) - centers(c, 0), dy = voxels(v, 1) - centers(c, 1),
                  dz = voxels(v, 2) - centers(c, 2);
      const float d = dx * dx + dy * dy + dz * dz;
      if (d < best) best = d, winner = c;
    }
    ++counts[winner];
  }
  return counts;
}

// Where the cell counts differ: how many cells, and whether the first frame that differs is
// brute force's (then the k-d tree broke an exact tie the other way).
void printCellAgreement() {
  const int F = fastTable.frames(), K = fastTable.centers();
  size_t cells = 0;
  int first = -1;
  for (size_t n = 0; n < fastTable.cellVoxels.size(); ++n)
    if (fastTable.cellVoxels[n] != baselineTable.cellVoxels[n]) {
      ++cells;
      if (first < 0) first = static_cast<int>(n / static_cast<size_t>(K));
    }
  if (cells == 0) {
    std::printf("  fast vs baseline: cell voxel counts identical (%d frames)\n", F);
    return;
  }
  const auto begin = fastTable.cellVoxels.begin() + static_cast<std::ptrdiff_t>(first) * K;
  const bool brute =
      std::equal(begin, begin + K,
                 bruteForceCounts(data().voxels.grids[first], data().centers[first]).begin());
  std::printf(
      "  fast vs baseline: %zu of %zu cell counts differ; frame %d: fast %s brute force "
      "(nearest by distance, then index)\n",
      cells, fastTable.cellVoxels.size(), first, brute ? "equals" : "DIFFERS FROM");
}

// The largest difference between the two tables, per metric, and whether the cells agree.
void printAgreement() {
  if (fastTable.frames() == 0 || baselineTable.frames() == 0) return;
  printCellAgreement();
  for (tvm::CenterMetric m : fastTable.available()) {
    double worst = 0;
    const auto a = fastTable.values(m), b = baselineTable.values(m);
    for (size_t n = 0; n < a.size(); ++n)
      worst = std::max(worst, static_cast<double>(std::abs(a[n] - b[n])));
    std::printf("    %-20s largest difference %.3g\n", std::string(tvm::info(m).key).c_str(),
                worst);
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  const Data& d = data();
  double voxels = 0;
  for (const tvm::VoxelGrid& g : d.voxels.grids)
    voxels += static_cast<double>(g.occupiedCount()) / kFrames;
  std::printf(
      "\nPer-center metrics, %d frames x %d centers at grid %d, %.0f voxels per frame "
      "(%u hardware threads):\n",
      kFrames, kCenters, kGrid, voxels, std::thread::hardware_concurrency());
  for (const auto& [name, s] : seconds)
    std::printf("  %-24s %8.3f s wall%s\n", name.c_str(), s,
                cpuSeconds.count(name)
                    ? (", " + std::to_string(cpuSeconds[name]).substr(0, 6) + " s CPU").c_str()
                    : "");
  if (seconds.count("metrics") && seconds.count("baseline"))
    std::printf("  metrics / per-frame baseline: %.3f (%.1fx faster); budget 2 s: %s\n",
                seconds["metrics"] / seconds["baseline"], seconds["baseline"] / seconds["metrics"],
                seconds["metrics"] <= 2.0 ? "met" : "NOT met");
  if (cpuSeconds.count("metrics") && cpuSeconds.count("baseline"))
    std::printf("  CPU time, metrics / baseline: %.3f; metrics' CPU / 2 cores: %.3f s\n",
                cpuSeconds["metrics"] / cpuSeconds["baseline"], cpuSeconds["metrics"] / 2);
  printAgreement();
  return 0;
}
