#pragma once
// `tvm inspect`'s per-center, per-frame metrics (pipeline/quality/center_metrics.h): measured
// on the grids the overall report uses, from a cache file when --metrics-cache names one that
// was made for these centers, voxels and options; their figures in the text report
// (--explain adds what each means) and in --json's "center_metrics".
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/model/progress.h"
#include "pipeline/model/sequence.h"
#include "pipeline/quality/center_metrics.h"
#include "pipeline/quality/frame_summary.h"
#include "pipeline/synth/ground_truth.h"

namespace tvm::cli {

struct InspectMetrics {
  CenterMetricsTable table;
  std::vector<FrameSummary> frames;
  MetricsOverall summary;
  bool fromCache = false;
  std::string cacheNote;  // why the cache was not used (empty when used or none asked for)
};

std::vector<Points> centersOf(const Sequence& sequence);

// Where each center should be: given trajectories (--truth-centers / --truth-surface) win,
// else a generated sample's skeleton carries frame 0's centers; nothing without either.
std::optional<std::vector<Points>> truthTrajectories(const Sequence& sequence,
                                                     const synth::GroundTruth* skeleton,
                                                     const std::vector<Points>* given);

InspectMetrics measureInspectMetrics(const std::vector<Points>& centers,
                                     const std::vector<VoxelGrid>& grids,
                                     const CenterMetricsOptions& options,
                                     const std::filesystem::path& cache, const Progress& progress);

// The text report's rows: each metric's mean and worst (center, frame), distances in mean
// spacings; with `explain`, a line under each saying what it means.
void printMetricsText(const InspectMetrics& m, bool explain);
// Footnotes of the overall rows printed before (what DFU, PCA compactness, … mean).
void printOverallExplanations();

}  // namespace tvm::cli
