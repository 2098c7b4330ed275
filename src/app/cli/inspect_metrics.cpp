#include "app/cli/inspect_metrics.h"

#include <iomanip>
#include <iostream>

#include "pipeline/quality/center_metrics_file.h"
#include "pipeline/quality/worst_centers.h"

namespace tvm::cli {

std::vector<Points> centersOf(const Sequence& sequence) {
  std::vector<Points> centers;
  for (const Frame& f : sequence.frames)
    centers.push_back(*f.centers);
  return centers;
}

std::optional<std::vector<Points>> truthTrajectories(const Sequence& sequence,
                                                     const synth::GroundTruth* skeleton,
                                                     const std::vector<Points>* given) {
  if (given) return *given;
  if (!skeleton) return std::nullopt;
  std::vector<Points> truth;
  const Points& first = *sequence.frames.front().centers;
  for (int f = 0; f < sequence.frameCount(); ++f)
    truth.push_back(synth::mapPoints(*skeleton, 0, f, first));
  return truth;
}

InspectMetrics measureInspectMetrics(const std::vector<Points>& centers,
                                     const std::vector<VoxelGrid>& grids,
                                     const CenterMetricsOptions& options,
                                     const std::filesystem::path& cache, const Progress& progress) {
  InspectMetrics out;
  const uint64_t key = cache.empty() ? 0 : centerMetricsKey(centers, voxelGridsKey(grids), options);
  if (!cache.empty()) {
    CachedCenterMetrics cached = readCenterMetricsFile(cache, key);
    if (cached.table) {
      out.table = std::move(*cached.table);
      out.fromCache = true;
    } else {
      out.cacheNote = cached.whyNot;
    }
  }
  if (!out.fromCache) {
    out.table = measureCenterMetrics(centers, grids, options, progress);
    if (!cache.empty()) writeCenterMetricsFile(cache, key, out.table);
  }
  out.frames = summarizeFrames(out.table);
  out.summary = summarizeSequence(out.table, out.frames);
  return out;
}

void printMetricsText(const InspectMetrics& m, bool explain) {
  const CenterMetricsTable& t = m.table;
  const double spacing = t.meanSpacing > 0 ? t.meanSpacing : 1.0;
  std::cout << "\nper-center metrics (mean and worst magnitude over centers and frames; "
               "distances / mean spacing)\n";
  std::cout << std::left << std::setw(28) << "metric" << std::right << std::setw(11) << "mean"
            << std::setw(11) << "worst"
            << "  at center, frame\n";
  for (CenterMetric metric : t.available()) {
    const CenterMetricInfo& i = info(metric);
    const double k = i.unit == MetricUnit::Distance ? 1.0 / spacing : 1.0;
    const MetricSummary& s = m.summary[metric];
    std::cout << std::left << std::setw(28) << i.label << std::right << std::fixed
              << std::setprecision(4) << std::setw(11) << s.mean * k << std::setw(11) << s.max * k
              << std::defaultfloat << "  " << s.maxCenter << ", "
              << m.summary.maxFrame[index(metric)] << "\n";
    if (explain) std::cout << "    " << i.explanation << "\n";
  }
  std::cout << std::setprecision(6);
  if (m.fromCache) std::cout << "(per-center metrics read from the cache)\n";
}

void printOverallExplanations() {
  std::cout << "\nwhat the figures mean:\n"
               "  DFU: deviation from uniformity, std / mean of the cells' voxel counts per "
               "frame (0: even cells)\n"
               "  centers outside: centers whose voxel is not inside the frame's volume\n"
               "  PCA compactness: % of the trajectories' energy beyond the first N principal "
               "components (0: a motion of N modes; jitter raises it)\n"
               "  irregularity: std / mean of each center's RMS distance to its nearest other "
               "trajectory (0: evenly spaced)\n"
               "  cell-volume drift: RMS over centers of (cell's volume share / its frame-0 "
               "share − 1), the cells' sizes changing, not their positions\n"
               "  Kabsch RMSD: RMS residual of each neighbourhood's rigid fit from the previous "
               "frame (0: rigid)\n"
               "  / spacing: in mean nearest-center distances of frame 0\n"
               "  per-frame columns: DFU, centers outside, cell-volume drift RMS, Kabsch RMSD "
               "RMS / spacing, ground-truth RMSE / spacing\n";
}

}  // namespace tvm::cli
