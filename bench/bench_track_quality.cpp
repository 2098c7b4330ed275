// Tracking quality on the published `pent` (issue #5 item 7): our centers against the
// reference tracker's centers shipped with it, both measured with our metrics on the same
// grid — RMS deviation from the true rigid rotation (frame-0 centers turned by k·360/49°
// about y; the reference's: 0.0101 RMS, worst frame 0.030), DFU, PCA compactness and
// irregularity — printed side by side with the ratio ours / reference (< 1: ours is better).
// TVM_BENCH_QUALITY_GRID, _CENTERS, _FRAMES override grid 256, 1000 centers, all 50 frames;
// TVM_BENCH_QUALITY_REFINE=1 adds a refined run; TVM_BENCH_QUALITY_OMEGA sets the update's
// over-relaxation, TVM_BENCH_QUALITY_MIN_FILTER=1 the min affinity filter and
// TVM_BENCH_QUALITY_CONVERGENCE the per-frame stopping move (× voxel size),
// TVM_BENCH_QUALITY_MAX_ITERATIONS the per-frame iteration cap, TVM_BENCH_QUALITY_LLOYD the
// frame-0 Lloyd steps, TVM_BENCH_QUALITY_BETA the data weight β, TVM_BENCH_QUALITY_REST the
// elastic (rest-shape) ARAP weight λ, TVM_BENCH_QUALITY_BLEND=1 blends it into the shape
// prior (TrackingSettings::restShapeBlend); TVM_BENCH_QUALITY_PER_FRAME=1
// prints per frame the iterations, the last move, the deviation and how much of it is a
// turn about y (lag or lead of the whole shape) rather than centers sliding;
// TVM_BENCH_QUALITY_PCA_RESIDUAL=1 where PCA compactness's residual lies (per frame, per
// center); TVM_BENCH_QUALITY_SEQUENCE=prism tracks the exact (not remeshed) prism instead,
// with the truth as its reference.
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "pipeline/formats/sequence_loader.h"
#include "pipeline/geometry/trajectory_metrics.h"
#include "pipeline/quality/tracking_quality.h"
#include "pipeline/track/refinement.h"
#include "pipeline/track/tracker.h"
#include "pipeline/track/voxel_cells.h"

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

// Frame k's deviation split into the best extra turn φ about y (positive: ahead of the
// truth) and what is left after undoing it.
struct FrameDeviation {
  double rms = 0, turnDegrees = 0, residualRms = 0;
};
FrameDeviation frameDeviation(const tvm::Points& first, const tvm::Points& frame, size_t k) {
  const double theta = static_cast<double>(k) * 2.0 * std::numbers::pi / 49.0;
  const double c = std::cos(theta), s = std::sin(theta);
  std::vector<Eigen::Vector3d> expected;
  double C = 0, S = 0, sum = 0;
  for (Eigen::Index i = 0; i < first.rows(); ++i) {
    const double x = first(i, 0), y = first(i, 1), z = first(i, 2);
    expected.emplace_back(x * c + z * s, y, -x * s + z * c);
    const Eigen::Vector3d a = frame.row(i).cast<double>().transpose();
    const Eigen::Vector3d& e = expected.back();
    // a ≈ R_y(φ) e maximises cos φ Σ(a·e)_xz + sin φ Σ(a_x e_z − a_z e_x).
    C += a.x() * e.x() + a.z() * e.z();
    S += a.x() * e.z() - a.z() * e.x();
    sum += (a - e).squaredNorm();
  }
  const double phi = std::atan2(S, C), cp = std::cos(phi), sp = std::sin(phi);
  double residual = 0;
  for (Eigen::Index i = 0; i < first.rows(); ++i) {
    const Eigen::Vector3d& e = expected[static_cast<size_t>(i)];
    const Eigen::Vector3d turned(e.x() * cp + e.z() * sp, e.y(), -e.x() * sp + e.z() * cp);
    residual += (frame.row(i).cast<double>().transpose() - turned).squaredNorm();
  }
  const double n = static_cast<double>(std::max<Eigen::Index>(1, first.rows()));
  // R_y(φ) is a turn by φ in the data README's sense (x' = x cos φ + z sin φ).
  return {std::sqrt(sum / n), phi * 180.0 / std::numbers::pi, std::sqrt(residual / n)};
}

// Per center, the RMS over frames of the second difference of its deviation from the true
// rotation (d^{k+1} − 2 d^k + d^{k−1}, voxel sizes) from frame 4 on (the first frames' lag
// would dominate): frame-to-frame jitter, which a smooth lag or slow drift barely shows in.
void printJitter(const char* label, const std::vector<tvm::Points>& centers, double voxelSize) {
  const size_t F = centers.size();
  constexpr size_t kFrom = 4;
  if (F < kFrom + 2) return;
  const Eigen::Index K = centers[0].rows();
  const auto deviation = [&](size_t k, Eigen::Index i) {
    const double theta = static_cast<double>(k) * 2.0 * std::numbers::pi / 49.0;
    const double c = std::cos(theta), s = std::sin(theta);
    const double x = centers[0](i, 0), y = centers[0](i, 1), z = centers[0](i, 2);
    return Eigen::Vector3d(centers[k].row(i).cast<double>().transpose() -
                           Eigen::Vector3d(x * c + z * s, y, -x * s + z * c));
  };
  std::vector<double> perCenter(static_cast<size_t>(K));
  double total = 0;
  for (Eigen::Index i = 0; i < K; ++i) {
    double sum = 0;
    for (size_t k = kFrom; k + 1 < F; ++k)
      sum += (deviation(k + 1, i) - 2.0 * deviation(k, i) + deviation(k - 1, i)).squaredNorm();
    total += sum;
    perCenter[static_cast<size_t>(i)] =
        std::sqrt(sum / static_cast<double>(F - 1 - kFrom)) / voxelSize;
  }
  std::vector<double> sorted = perCenter;
  std::sort(sorted.begin(), sorted.end());
  const auto at = [&](double q) { return sorted[static_cast<size_t>(q * (sorted.size() - 1))]; };
  std::printf("%-10s jitter (voxels): RMS %.4f  median %.4f  p90 %.4f  p99 %.4f  max %.4f\n", label,
              std::sqrt(total / static_cast<double>(K * (F - 1 - kFrom))) / voxelSize, at(0.5),
              at(0.9), at(0.99), sorted.back());
  if (std::getenv("TVM_BENCH_QUALITY_JITTER_TOP") == nullptr) return;
  std::vector<Eigen::Index> order(static_cast<size_t>(K));
  for (Eigen::Index i = 0; i < K; ++i)
    order[static_cast<size_t>(i)] = i;
  std::sort(order.begin(), order.end(), [&](auto a, auto b) {
    return perCenter[static_cast<size_t>(a)] > perCenter[static_cast<size_t>(b)];
  });
  for (size_t n = 0; n < 12; ++n) {
    const Eigen::Index i = order[n];
    std::printf("  center %4lld jitter %.3f  y %.3f  r %.3f  per frame:", static_cast<long long>(i),
                perCenter[static_cast<size_t>(i)], centers[0](i, 1),
                std::hypot(centers[0](i, 0), centers[0](i, 2)));
    for (size_t k = kFrom; k + 1 < F; ++k)
      std::printf(
          " %.2f",
          (deviation(k + 1, i) - 2.0 * deviation(k, i) + deviation(k - 1, i)).norm() / voxelSize);
    std::printf("\n");
  }
}

// How much of a cell's centroid is voxelization noise: frame-0 centers turned by the true
// rotation into frame k, their cells' centroids in frame k's grid against frame 0's
// centroids turned likewise (voxel sizes).
void printCentroidNoise(const tvm::Points& first, const tvm::SequenceVoxels& voxels) {
  const tvm::VoxelSet v0 = tvm::voxelSetOf(voxels.grids[0]);
  const int K = static_cast<int>(first.rows());
  const auto m0 = tvm::cellMoments(v0, tvm::assignToNearest(v0.centers, first), K, false);
  for (size_t k = 1; k < std::min<size_t>(6, voxels.grids.size()); ++k) {
    const double theta = static_cast<double>(k) * 2.0 * std::numbers::pi / 49.0;
    const double c = std::cos(theta), s = std::sin(theta);
    const auto turn = [&](const Eigen::Vector3d& p) {
      return Eigen::Vector3d(p.x() * c + p.z() * s, p.y(), -p.x() * s + p.z() * c);
    };
    tvm::Points turned(K, 3);
    for (int i = 0; i < K; ++i)
      turned.row(i) = turn(first.row(i).cast<double>().transpose()).cast<float>().transpose();
    const tvm::VoxelSet vk = tvm::voxelSetOf(voxels.grids[k]);
    const auto mk = tvm::cellMoments(vk, tvm::assignToNearest(vk.centers, turned), K, false);
    std::vector<double> d(static_cast<size_t>(K));
    double sum = 0;
    int worst = 0;
    for (int i = 0; i < K; ++i) {
      d[i] = (mk[i].mean - turn(m0[i].mean)).norm() / voxels.voxelSize;
      sum += d[i] * d[i];
      if (d[i] > d[worst]) worst = i;
    }
    std::vector<double> sorted = d;
    std::sort(sorted.begin(), sorted.end());
    std::printf(
        "centroid noise frame %zu: RMS %.4f median %.4f p99 %.4f max %.4f voxels (center %d: y "
        "%.3f r %.3f; %lld vs %lld voxels)\n",
        k, std::sqrt(sum / K), sorted[K / 2], sorted[static_cast<size_t>(0.99 * (K - 1))],
        sorted.back(), worst, first(worst, 1), std::hypot(first(worst, 0), first(worst, 2)),
        static_cast<long long>(mk[worst].count), static_cast<long long>(m0[worst].count));
  }
}

void printPerFrame(const tvm::TrackingResult& tracked, const std::vector<tvm::Points>& shipped,
                   double voxelSize) {
  std::printf("\n%5s %5s %10s | %10s %9s %10s | %10s %9s %10s\n", "frame", "iter", "move/vox",
              "ours RMS", "turn deg", "residual", "ref RMS", "turn deg", "residual");
  for (size_t k = 1; k < tracked.centers.size(); ++k) {
    const FrameDeviation o = frameDeviation(tracked.centers[0], tracked.centers[k], k);
    const FrameDeviation r = frameDeviation(shipped[0], shipped[k], k);
    std::printf("%5zu %5d %10.4f | %10.5f %9.4f %10.5f | %10.5f %9.4f %10.5f\n", k,
                tracked.frames[k].iterations, tracked.frames[k].lastMove / voxelSize, o.rms,
                o.turnDegrees, o.residualRms, r.rms, r.turnDegrees, r.residualRms);
  }
}

// Where PCA compactness's residual sits: the trajectories (K × 3F, centered) minus their
// best rank-`components` approximation, as RMS per frame and per-center percentiles (voxels).
void printPcaResidual(const char* label, const std::vector<tvm::Points>& centers, double voxelSize,
                      int components) {
  const Eigen::Index K = centers[0].rows(), F = static_cast<Eigen::Index>(centers.size());
  Eigen::MatrixXd X(K, 3 * F);
  for (Eigen::Index f = 0; f < F; ++f)
    X.middleCols(3 * f, 3) = centers[static_cast<size_t>(f)].cast<double>();
  X.rowwise() -= X.colwise().mean();
  const Eigen::BDCSVD<Eigen::MatrixXd> svd(X, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::Index keep = std::min<Eigen::Index>(components, svd.singularValues().size());
  const Eigen::MatrixXd R = X - svd.matrixU().leftCols(keep) *
                                    svd.singularValues().head(keep).asDiagonal() *
                                    svd.matrixV().leftCols(keep).transpose();
  std::printf("%-10s PCA residual (rank %d) RMS per frame (voxels):", label, components);
  for (Eigen::Index f = 0; f < F; ++f)
    std::printf(" %.3f", std::sqrt(R.middleCols(3 * f, 3).squaredNorm() / static_cast<double>(K)) /
                             voxelSize);
  std::vector<double> perCenter(static_cast<size_t>(K));
  for (Eigen::Index i = 0; i < K; ++i)
    perCenter[static_cast<size_t>(i)] =
        std::sqrt(R.row(i).squaredNorm() / static_cast<double>(F)) / voxelSize;
  std::sort(perCenter.begin(), perCenter.end());
  std::printf("\n%-10s   per center: median %.3f p90 %.3f p99 %.3f max %.3f; all %.4f\n", label,
              perCenter[perCenter.size() / 2], perCenter[perCenter.size() * 9 / 10],
              perCenter[perCenter.size() * 99 / 100], perCenter.back(),
              std::sqrt(R.squaredNorm() / static_cast<double>(K * F)) / voxelSize);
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
  // `prism` (the same rotation, exact meshes, no shipped centers) separates what the
  // remeshing of `pent` adds from what the tracker does: its "reference" is the truth.
  const char* data = std::getenv("TVM_BENCH_QUALITY_SEQUENCE");
  const std::string name = data ? data : "pent";
  const std::filesystem::path folder = std::filesystem::path(TVM_SHARED_DATA) / name;
  if (!std::filesystem::exists(folder)) {
    std::printf("shared data '%s' not found beside the checkout: nothing to measure\n",
                name.c_str());
    return 0;
  }
  tvm::Sequence pent = tvm::loadSequence(folder);
  const int frames =
      std::min(envInt("TVM_BENCH_QUALITY_FRAMES", pent.frameCount()), pent.frameCount());
  pent.frames.resize(static_cast<size_t>(frames));
  std::vector<tvm::Points> shipped;
  for (tvm::Frame& f : pent.frames) {
    if (f.centers) shipped.push_back(*f.centers);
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
  settings.maxIterations = envInt("TVM_BENCH_QUALITY_MAX_ITERATIONS", settings.maxIterations);
  if (const char* beta = std::getenv("TVM_BENCH_QUALITY_BETA")) settings.beta = std::atof(beta);
  if (const char* rest = std::getenv("TVM_BENCH_QUALITY_REST"))
    settings.restShapeWeight = std::atof(rest);
  settings.restShapeBlend = envInt("TVM_BENCH_QUALITY_BLEND", settings.restShapeBlend) != 0;
  settings.sampling.iterations = envInt("TVM_BENCH_QUALITY_LLOYD", settings.sampling.iterations);
  std::printf("tracker: max iterations %d, Lloyd steps %d, beta %.3g, rest-shape weight %.3g\n",
              settings.maxIterations, settings.sampling.iterations, settings.beta,
              settings.restShapeWeight);
  std::printf("tracker: over-relaxation %.2f, affinity filter %s, convergence %.3f voxel\n",
              settings.overRelaxation,
              settings.filter == tvm::AffinityFilter::Min ? "min (max over frames)" : "iir",
              settings.convergence);
  std::printf("%s: %d frames, grid %d, %d centers (reference: %lld centers)\n", name.c_str(),
              frames, settings.voxelizer.resolution, settings.sampling.centers,
              static_cast<long long>(shipped.empty() ? 0 : shipped[0].rows()));
  const auto start = std::chrono::steady_clock::now();
  const tvm::SequenceVoxels voxels = tvm::voxelizeSequence(pent, settings.voxelizer);
  if (envInt("TVM_BENCH_QUALITY_CENTROID_NOISE", 0) != 0 && !shipped.empty()) {
    printCentroidNoise(shipped[0], voxels);
    return 0;
  }
  const tvm::TrackingResult tracked = tvm::trackVoxels(voxels, settings);
  const double trackSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("tracked in %.1f s (%.2f s per frame; voxel size %.5f)\n", trackSeconds,
              trackSeconds / frames, voxels.voxelSize);

  if (shipped.empty())  // no reference: the truth, our frame 0 turned
    for (size_t k = 0; k < tracked.centers.size(); ++k) {
      const double theta = static_cast<double>(k) * 2.0 * std::numbers::pi / 49.0;
      const Eigen::Matrix3f turn =
          Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()).toRotationMatrix().cast<float>();
      shipped.push_back(tracked.centers[0] * turn.transpose());
    }
  if (envInt("TVM_BENCH_QUALITY_PER_FRAME", 0) != 0)
    printPerFrame(tracked, shipped, voxels.voxelSize);
  std::printf("\n");
  printJitter("reference", shipped, voxels.voxelSize);
  printJitter("ours", tracked.centers, voxels.voxelSize);
  if (envInt("TVM_BENCH_QUALITY_PCA_RESIDUAL", 0) != 0) {
    printPcaResidual("reference", shipped, voxels.voxelSize, 10);
    printPcaResidual("ours", tracked.centers, voxels.voxelSize, 10);
  }
  const Figures reference = measure(pent, shipped, voxels);
  const Figures ours = measure(pent, tracked.centers, voxels);
  if (envInt("TVM_BENCH_QUALITY_PER_FRAME", 0) != 0) {
    std::printf("\nDFU per frame, reference / ours:\n");
    for (size_t f = 0; f < ours.quality.frames.size(); ++f)
      std::printf("%zu %.4f %.4f%s", f, reference.quality.frames[f].dfu, ours.quality.frames[f].dfu,
                  f % 5 == 4 ? "\n" : " | ");
    std::printf("\n");
  }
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
