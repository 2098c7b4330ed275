#pragma once
// `tvm inspect A --compare B`: two trackings of the same meshes measured on A's voxels (the
// same meshes give the same voxels), side by side per frame and overall, and per center where
// the center counts match (text, and --json's "compare").
#include <nlohmann/json.hpp>
#include <string>

#include "app/cli/inspect_metrics.h"
#include "pipeline/quality/metrics_comparison.h"

namespace tvm::cli {

struct InspectComparison {
  std::string folder, name;
  int centers = 0;
  InspectMetrics metrics;
  MetricsComparison comparison;
};

// Throws Error naming B when its frames are not A's meshes (frame, vertex or triangle
// counts) or it has no centers.
InspectComparison compareWith(const Sequence& a, const InspectMetrics& measuredA,
                              const std::string& folderB, const std::vector<VoxelGrid>& grids,
                              CenterMetricsOptions options, const synth::GroundTruth* skeleton,
                              const std::vector<Points>* givenTruth, const Progress& progress);

void printComparisonText(const InspectMetrics& a, const InspectComparison& b, bool explain);
nlohmann::json comparisonJson(const InspectComparison& b);

}  // namespace tvm::cli
