// Tracking on real-capture-like data (issue 12): `bcn`, a real motion-capture human remeshed
// per frame with ground truth (1000 true centers per frame, and `dyn/`, a surface whose vertex
// v is the same material point in every frame). Tracks with the defaults and with the
// published update (rest-shape weight 0) in the same run, each from the tracker's own
// frame-0 sampling and from the true frame-0 centers, and prints side by side:
//  - per frame: the truth's own DFU and each run's, and each run's drift from the truth in
//    mean center spacings (own sampling: its centers carried by `dyn/`);
//  - overall: DFU mean / max, PCA compactness, irregularity, Kabsch RMSD, centers outside,
//    cell-volume drift, worst-frame truth drift, loop closure (frame 99 is frame 0's shape:
//    RMS ‖c^99 − c^0‖ in voxels), frame-0 sampling time and tracking seconds per frame.
// TVM_BENCH_CAPTURE_GRID (256), _FRAMES (all), _CENTERS (1000), _RUNS (a comma list of
// default,published,default-truth,published-truth; all by default), _PER_FRAME (1: every
// frame, else every 5th); _ANDERSON, _MAX_ITERATIONS, _OMEGA, _REST, _REST_TOLERANCE, _BETA,
// _ALPHA, _MIN_FILTER, _MOTION_FALLOFF, _PROXIMITY_FALLOFF override the tracker's settings
// for every run.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include "pipeline/formats/sequence_loader.h"
#include "pipeline/quality/tracking_quality.h"
#include "pipeline/quality/truth_drift.h"
#include "pipeline/track/affinity_graph.h"
#include "pipeline/track/tracker.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

int envInt(const char* name, int fallback) {
  const char* text = std::getenv(name);
  return text ? std::atoi(text) : fallback;
}

std::vector<tvm::Mesh> readSurfaces(const fs::path& folder, size_t frames) {
  const tvm::Sequence dyn = tvm::loadSequence(folder);
  std::vector<tvm::Mesh> meshes;
  for (size_t f = 0; f < std::min(frames, dyn.frames.size()); ++f)
    meshes.push_back({dyn.frames[f].vertices, dyn.frames[f].triangles});
  return meshes;
}

double envDouble(const char* name, double fallback) {
  const char* text = std::getenv(name);
  return text ? std::atof(text) : fallback;
}

// Method knobs under study, applied to every run (the published runs then set λ = 0).
void applyOverrides(tvm::TrackingSettings& s) {
  s.andersonDepth = envInt("TVM_BENCH_CAPTURE_ANDERSON", s.andersonDepth);
  s.maxIterations = envInt("TVM_BENCH_CAPTURE_MAX_ITERATIONS", s.maxIterations);
  s.overRelaxation = envDouble("TVM_BENCH_CAPTURE_OMEGA", s.overRelaxation);
  s.restShapeWeight = envDouble("TVM_BENCH_CAPTURE_REST", s.restShapeWeight);
  s.restShapeTolerance = envDouble("TVM_BENCH_CAPTURE_REST_TOLERANCE", s.restShapeTolerance);
  s.beta = envDouble("TVM_BENCH_CAPTURE_BETA", s.beta);
  s.alpha = envDouble("TVM_BENCH_CAPTURE_ALPHA", s.alpha);
  if (envInt("TVM_BENCH_CAPTURE_MIN_FILTER", 0) != 0) s.filter = tvm::AffinityFilter::Min;
  s.motionFalloff = envDouble("TVM_BENCH_CAPTURE_MOTION_FALLOFF", s.motionFalloff);
  s.proximityFalloff = envDouble("TVM_BENCH_CAPTURE_PROXIMITY_FALLOFF", s.proximityFalloff);
  s.rigidExtrapolation = envInt("TVM_BENCH_CAPTURE_RIGID_GUESS", s.rigidExtrapolation) != 0;
  std::printf(
      "settings: anderson %d, max iterations %d, omega %.2f, rest %.2f / tol %.2f, "
      "beta %.2f, rigid guess %d, alpha %.3f, filter %s, falloffs %.2f / %.2f\n",
      s.andersonDepth, s.maxIterations, s.overRelaxation, s.restShapeWeight, s.restShapeTolerance,
      s.beta, s.rigidExtrapolation ? 1 : 0, s.alpha,
      s.filter == tvm::AffinityFilter::Min ? "min" : "iir", s.proximityFalloff, s.motionFalloff);
}

struct Run {
  std::string name;
  bool published = false, fromTruth = false;
  tvm::TrackingResult result;
  tvm::SequenceQuality quality;
  tvm::TruthDrift drift;
  tvm::LoopClosure loop;
  double seconds = 0;
};

tvm::SequenceQuality measure(const tvm::Sequence& sequence, const std::vector<tvm::Points>& centers,
                             const tvm::SequenceVoxels& voxels) {
  tvm::Sequence copy = sequence;
  for (size_t f = 0; f < copy.frames.size(); ++f) {
    copy.frames[f].centers = centers[f];
    copy.frames[f].centerTransforms.reset();
  }
  return tvm::measureQuality(copy, voxels.grids);
}

void printOverall(const std::vector<Run>& runs, const tvm::SequenceQuality& truth, double spacing,
                  double voxel) {
  std::printf("\n%-18s %8s %8s %8s %8s %8s %8s %8s %9s %9s %8s %8s\n", "run", "DFUmean", "DFUmax",
              "PCA%", "irreg", "RMSD/sp", "outside", "volDrift", "drift/sp", "loop/vox", "sample s",
              "s/frame");
  std::printf("%-18s %8.4f %8.4f %8.5f %8.4f %8.4f %8lld %8.4f %9s %9s\n", "truth", truth.meanDfu,
              truth.maxDfu, truth.pcaCompactness, truth.irregularity, truth.kabschRmsd / spacing,
              static_cast<long long>(truth.totalOutside), truth.volumeDrift, "-", "-");
  for (const Run& r : runs) {
    const size_t frames = r.result.centers.size();
    const double perFrame =
        frames > 1 ? (r.seconds - r.result.seconds.sample) / static_cast<double>(frames - 1) : 0.0;
    std::printf("%-18s %8.4f %8.4f %8.5f %8.4f %8.4f %8lld %8.4f %9.3f %9.2f %8.2f %8.2f\n",
                r.name.c_str(), r.quality.meanDfu, r.quality.maxDfu, r.quality.pcaCompactness,
                r.quality.irregularity, r.quality.kabschRmsd / spacing,
                static_cast<long long>(r.quality.totalOutside), r.quality.volumeDrift,
                r.drift.maxRms / spacing, r.loop.rms / voxel, r.result.seconds.sample, perFrame);
  }
  std::printf(
      "(drift/sp: worst frame's RMS drift from the truth / mean center spacing %.4f; "
      "loop/vox: RMS |c_last - c_0| / voxel %.5f)\n",
      spacing, voxel);
}

void printPerFrame(const std::vector<Run>& runs, const tvm::SequenceQuality& truth, double spacing,
                   bool every) {
  std::printf("\nper frame: truth DFU, then per run DFU and drift/spacing\n%5s %7s", "frame",
              "truth");
  for (const Run& r : runs)
    std::printf(" | %-18s", r.name.c_str());
  std::printf("\n");
  for (size_t f = 0; f < truth.frames.size(); ++f) {
    if (!every && f % 5 != 0 && f + 1 != truth.frames.size()) continue;
    std::printf("%5zu %7.4f", f, truth.frames[f].dfu);
    for (const Run& r : runs)
      std::printf(" | %8.4f %9.3f", r.quality.frames[f].dfu, r.drift.rms[f] / spacing);
    std::printf("\n");
  }
}

// Where the drift is: drift in the last frame by height band of the frame-0 position, and the
// centers that drift most.
void printWorstCenters(const Run& run, const std::vector<tvm::Points>& truth, double spacing) {
  const tvm::Points& first = truth.front();
  const size_t last = run.result.centers.size() - 1;
  const double low = first.col(1).minCoeff(), high = first.col(1).maxCoeff();
  constexpr int kBands = 6;
  double sum[kBands] = {}, count[kBands] = {};
  for (Eigen::Index i = 0; i < first.rows(); ++i) {
    const int band =
        std::min(kBands - 1, static_cast<int>((first(i, 1) - low) / (high - low) * kBands));
    const double e = (run.result.centers[last].row(i) - truth[last].row(i)).norm() / spacing;
    sum[band] += e * e, count[band] += 1;
  }
  std::printf("  last-frame drift by height band (low to high): ");
  for (int b = 0; b < kBands; ++b)
    std::printf("%.2f (%g)  ", count[b] > 0 ? std::sqrt(sum[b] / count[b]) : 0.0, count[b]);
  std::printf("\n");
  std::vector<double> e;
  for (Eigen::Index i = 0; i < first.rows(); ++i)
    e.push_back((run.result.centers[last].row(i) - truth[last].row(i)).norm() / spacing);
  std::sort(e.begin(), e.end());
  std::printf(
      "  last-frame drift / spacing: median %.3f, 90%% %.3f, 99%% %.3f, max %.3f; RMS "
      "without the worst 1%%: %.3f\n",
      e[e.size() / 2], e[e.size() * 9 / 10], e[e.size() * 99 / 100], e.back(),
      std::sqrt(std::inner_product(e.begin(), e.end() - static_cast<long>(e.size() / 100),
                                   e.begin(), 0.0) /
                static_cast<double>(e.size() - e.size() / 100)));
}

}  // namespace

int main() {
  const fs::path folder = fs::path(TVM_SHARED_DATA) / "bcn";
  if (!fs::exists(folder)) {
    std::printf("shared data 'bcn' not found beside the checkout: nothing to measure\n");
    return 0;
  }
  tvm::Sequence bcn = tvm::loadSequence(folder);
  const int frames =
      std::min(envInt("TVM_BENCH_CAPTURE_FRAMES", bcn.frameCount()), bcn.frameCount());
  bcn.frames.resize(static_cast<size_t>(frames));
  std::vector<tvm::Points> truth;
  for (const tvm::Frame& f : bcn.frames)
    truth.push_back(*f.centers);
  const std::vector<tvm::Mesh> surfaces = readSurfaces(folder / "dyn", truth.size());

  tvm::TrackingSettings settings;
  settings.voxelizer.resolution = envInt("TVM_BENCH_CAPTURE_GRID", 256);
  settings.sampling.centers = static_cast<int>(truth[0].rows());
  applyOverrides(settings);
  const tvm::SequenceVoxels voxels = tvm::voxelizeSequence(bcn, settings.voxelizer);
  const double spacing = tvm::meanCenterSpacing(truth[0]);
  std::printf("bcn: %d frames, grid %d (voxel %.5f m), %d centers, true spacing %.4f m\n", frames,
              settings.voxelizer.resolution, voxels.voxelSize, settings.sampling.centers, spacing);
  const tvm::SequenceQuality truthQuality = measure(bcn, truth, voxels);
  // How well `dyn/` carries centers: the true frame-0 centers carried against the truth.
  const tvm::TruthDrift carried =
      tvm::measureTruthDrift(tvm::carryBySurface(truth[0], surfaces), truth);
  std::printf("truth carried by dyn/ vs the true centers: worst frame %d, RMS %.3f spacings\n",
              carried.worstFrame, carried.maxRms / spacing);

  if (envInt("TVM_BENCH_CAPTURE_CARRY_DETAIL", 0) != 0) {
    std::vector<int> order(carried.centerWorst.size());
    for (size_t i = 0; i < order.size(); ++i)
      order[i] = static_cast<int>(i);
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return carried.centerWorst[a] > carried.centerWorst[b]; });
    for (int k = 0; k < 30; ++k)
      std::printf("  center %d at (%.3f %.3f %.3f): worst %.3f m\n", order[k],
                  truth[0](order[k], 0), truth[0](order[k], 1), truth[0](order[k], 2),
                  carried.centerWorst[order[k]]);
    int over = 0;
    for (double e : carried.centerWorst)
      over += e > spacing;
    std::printf("  %d centers carried more than a spacing off at some frame\n", over);
  }
  const char* list = std::getenv("TVM_BENCH_CAPTURE_RUNS");
  std::stringstream names(list ? list : "default,published,default-truth,published-truth");
  std::vector<Run> runs;
  for (std::string name; std::getline(names, name, ',');) {
    Run run;
    run.name = name;
    run.published = name.rfind("published", 0) == 0;
    run.fromTruth = name.find("truth") != std::string::npos;
    tvm::TrackingSettings s = settings;
    if (run.published) s.restShapeWeight = 0;
    tvm::TrackingHooks hooks;
    if (run.fromTruth) hooks.firstCenters = &truth[0];
    const auto start = Clock::now();
    run.result = tvm::trackVoxels(voxels, s, {}, hooks);
    run.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    run.quality = measure(bcn, run.result.centers, voxels);
    run.drift = tvm::measureTruthDrift(
        run.result.centers,
        run.fromTruth ? truth : tvm::carryBySurface(run.result.centers[0], surfaces));
    run.loop = tvm::loopClosure(run.result.centers.front(), run.result.centers.back());
    int capped = 0;
    double iterations = 0;
    for (size_t f = 1; f < run.result.frames.size(); ++f) {
      iterations += run.result.frames[f].iterations;
      capped +=
          run.result.frames[f].iterations >= (f == 1 ? s.maxIterationsFirstStep : s.maxIterations);
    }
    std::printf("%s: %.1f s, %.1f iterations per frame, %d frames at the cap\n", name.c_str(),
                run.seconds, iterations / std::max<size_t>(1, run.result.frames.size() - 1),
                capped);
    if (run.fromTruth && envInt("TVM_BENCH_CAPTURE_WORST", 0) != 0)
      printWorstCenters(run, truth, spacing);
    std::fflush(stdout);
    runs.push_back(std::move(run));
  }
  printPerFrame(runs, truthQuality, spacing, envInt("TVM_BENCH_CAPTURE_PER_FRAME", 0) != 0);
  printOverall(runs, truthQuality, spacing, voxels.voxelSize);
  return 0;
}
