// Tracking quality on the published `pent` (issue #5 item 7): our centers against the
// reference tracker's centers shipped with it, both measured with our metrics on the same
// grid — RMS deviation from the true rigid rotation (frame-0 centers turned by k·360/49°
// about y; the reference's: 0.0101 RMS, worst frame 0.030), DFU, PCA compactness and
// irregularity — printed side by side with the ratio ours / reference (< 1: ours is better).
// TVM_BENCH_QUALITY_GRID, _CENTERS, _FRAMES override grid 256, 1000 centers, all 50 frames;
// TVM_BENCH_QUALITY_REFINE=1 adds a refined run; TVM_BENCH_QUALITY_OMEGA sets the update's
// over-relaxation, TVM_BENCH_QUALITY_MIN_FILTER=1 the min affinity filter and
// TVM_BENCH_QUALITY_CONVERGENCE the per-frame stopping move (× voxel size).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "pipeline/formats/sequence_loader.h"
#include "pipeline/quality/tracking_quality.h"
#include "pipeline/quality/trajectory_metrics.h"
#include "pipeline/track/refinement.h"
#include "pipeline/track/tracker.h"

namespace {

int envInt(const char* name, int fallback) {
  const char* text = std::getenv(name);
  return text ? std::atoi(text) : fallback;
}

struct RotationError {
  double rms = 0, worst = 0;
  int worstFrame = 0;
};

// Per frame k ≥ 1 the RMS over centers of ‖c_i^k − R_y(θ_k) c_i^0‖; overall the RMS over
// those frames.
RotationError rotationError(const std::vector<tvm::Points>& centers) {
  RotationError e;
  double sum = 0;
  for (size_t k = 1; k < centers.size(); ++k) {
    const double theta = static_cast<double>(k) * 2.0 * std::numbers::pi / 49.0;
    const double c = std::cos(theta), s = std::sin(theta);
    double frame = 0;
    for (Eigen::Index i = 0; i < centers[0].rows(); ++i) {
      const double x = centers[0](i, 0), y = centers[0](i, 1), z = centers[0](i, 2);
      const Eigen::Vector3d expected(x * c + z * s, y, -x * s + z * c);
      frame += (centers[k].row(i).cast<double>().transpose() - expected).squaredNorm();
    }
    frame /= static_cast<double>(centers[0].rows());
    sum += frame;
    if (std::sqrt(frame) > e.worst) e.worst = std::sqrt(frame), e.worstFrame = static_cast<int>(k);
  }
  e.rms = centers.size() > 1 ? std::sqrt(sum / static_cast<double>(centers.size() - 1)) : 0.0;
  return e;
}

struct Figures {
  RotationError rotation;
  tvm::SequenceQuality quality;
  double pca3 = 0;
  double seconds = 0;
};

Figures measure(tvm::Sequence sequence, const std::vector<tvm::Points>& centers,
                const tvm::SequenceVoxels& voxels) {
  for (size_t f = 0; f < sequence.frames.size(); ++f)
    sequence.frames[f].centers = centers[f];
  Figures out;
  out.rotation = rotationError(centers);
  out.quality = tvm::measureQuality(sequence, voxels.grids);
  out.pca3 = tvm::pcaCompactness(centers, 3);
  return out;
}

void row(const char* label, double reference, double ours, const char* better) {
  std::printf("%-34s %12.6f %12.6f %9.3f   (%s)\n", label, reference, ours,
              reference != 0 ? ours / reference : 0.0, better);
}

void print(const char* title, const Figures& ref, const Figures& ours) {
  std::printf("\n%s\n%-34s %12s %12s %9s\n", title, "", "reference", "ours", "ratio");
  row("rotation deviation RMS", ref.rotation.rms, ours.rotation.rms, "lower is better");
  row("rotation deviation worst frame", ref.rotation.worst, ours.rotation.worst, "lower is better");
  std::printf("%-34s %12d %12d\n", "  worst frame index", ref.rotation.worstFrame,
              ours.rotation.worstFrame);
  row("DFU mean", ref.quality.meanDfu, ours.quality.meanDfu, "lower is better");
  row("DFU max", ref.quality.maxDfu, ours.quality.maxDfu, "lower is better");
  row("PCA compactness (10 comp.) %", ref.quality.pcaCompactness, ours.quality.pcaCompactness,
      "lower is better");
  row("PCA compactness (3 comp.) %", ref.pca3, ours.pca3, "lower is better");
  row("irregularity", ref.quality.irregularity, ours.quality.irregularity, "lower is better");
  row("Kabsch RMSD", ref.quality.kabschRmsd, ours.quality.kabschRmsd, "lower is better");
  row("cell volume drift RMS", ref.quality.volumeDrift, ours.quality.volumeDrift,
      "lower is better");
  std::printf("%-34s %12lld %12lld\n", "centers outside (all frames)",
              static_cast<long long>(ref.quality.totalOutside),
              static_cast<long long>(ours.quality.totalOutside));
}

}  // namespace

int main() {
  const std::filesystem::path folder = std::filesystem::path(TVM_SHARED_DATA) / "pent";
  if (!std::filesystem::exists(folder)) {
    std::printf("shared data 'pent' not found beside the checkout: nothing to measure\n");
    return 0;
  }
  tvm::Sequence pent = tvm::loadSequence(folder);
  const int frames =
      std::min(envInt("TVM_BENCH_QUALITY_FRAMES", pent.frameCount()), pent.frameCount());
  pent.frames.resize(static_cast<size_t>(frames));
  std::vector<tvm::Points> shipped;
  for (tvm::Frame& f : pent.frames) {
    shipped.push_back(*f.centers);
    f.centers.reset();
    f.centerTransforms.reset();
  }

  tvm::TrackingSettings settings;
  settings.voxelizer.resolution = envInt("TVM_BENCH_QUALITY_GRID", 256);
  settings.sampling.centers = envInt("TVM_BENCH_QUALITY_CENTERS", 1000);
  // The tracker decisions under review: ω of the update and the affinity filter.
  if (const char* omega = std::getenv("TVM_BENCH_QUALITY_OMEGA"))
    settings.overRelaxation = std::atof(omega);
  if (envInt("TVM_BENCH_QUALITY_MIN_FILTER", 0) != 0) settings.filter = tvm::AffinityFilter::Min;
  if (const char* convergence = std::getenv("TVM_BENCH_QUALITY_CONVERGENCE"))
    settings.convergence = std::atof(convergence);
  std::printf("tracker: over-relaxation %.2f, affinity filter %s, convergence %.3f voxel\n",
              settings.overRelaxation,
              settings.filter == tvm::AffinityFilter::Min ? "min (max over frames)" : "iir",
              settings.convergence);
  std::printf("pent: %d frames, grid %d, %d centers (reference: %lld centers)\n", frames,
              settings.voxelizer.resolution, settings.sampling.centers,
              static_cast<long long>(shipped[0].rows()));
  const auto start = std::chrono::steady_clock::now();
  const tvm::SequenceVoxels voxels = tvm::voxelizeSequence(pent, settings.voxelizer);
  const tvm::TrackingResult tracked = tvm::trackVoxels(voxels, settings);
  const double trackSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("tracked in %.1f s (%.2f s per frame; voxel size %.5f)\n", trackSeconds,
              trackSeconds / frames, voxels.voxelSize);

  const Figures reference = measure(pent, shipped, voxels);
  const Figures ours = measure(pent, tracked.centers, voxels);
  print("forward tracking vs the reference's shipped centers", reference, ours);

  if (envInt("TVM_BENCH_QUALITY_REFINE", 0) != 0) {
    const auto t = std::chrono::steady_clock::now();
    const tvm::RefinementResult refined = tvm::refineTracking(voxels, tracked.centers, settings);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
    std::printf("\nrefined in %.1f s: %zu centers dropped, %d sweeps, energy %.6g -> %.6g\n",
                seconds, refined.dropped.size(), refined.sweeps, refined.energyBefore,
                refined.energyAfter);
    print("refined tracking vs the reference's shipped centers", reference,
          measure(pent, refined.centers, voxels));
  }
  return 0;
}
