#pragma once
// The metrics table's figures as JSON, the `center_metrics` object of `tvm inspect --json`
// (and the numbers the HTML report shows, which point into it by JSON pointer):
//
//   {"metrics": [{"key", "label", "unit", "explanation"}, …],   // the ones measured
//    "pca_components", "pca_residual_percent", "rigidity_neighbours",
//    "overall": {"dfu": {"mean", "max", "max_frame"},
//                "centers_outside": {"max", "total"},
//                "<key>": {"mean", "rms", "max", "max_center", "max_frame"}, …},
//    "per_frame": [{"frame", "dfu", "centers_outside", "voxels",
//                   "<key>": {"mean", "rms", "max", "max_center"}, …}, …],
//    "worst_centers": {"<key>": [{"center", "frame", "value"}, …], …}}  // worst first
//
// Distances are in world units, like the table; "mean" and "max" are of magnitudes.
#include <nlohmann/json.hpp>
#include <string>

#include "pipeline/quality/frame_summary.h"
#include "pipeline/quality/worst_centers.h"

namespace tvm {

std::string_view unitName(MetricUnit unit);  // "ratio", "flag", "distance"

nlohmann::json centerMetricsJson(const CenterMetricsTable& table,
                                 const std::vector<FrameSummary>& frames,
                                 const MetricsOverall& summary, size_t worstCount);

}  // namespace tvm
