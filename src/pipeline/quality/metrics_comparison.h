#pragma once
// Two trackings of the same meshes side by side (issue 15 item 5: two `tvm track` settings,
// or ours against the reference tracker's): each metric's per-frame and overall figures for
// both, and where the center counts match, per center the change of its mean magnitude over
// the frames (B − A: negative is better in B).
#include <array>
#include <nlohmann/json.hpp>
#include <vector>

#include "pipeline/quality/frame_summary.h"

namespace tvm {

struct MetricsComparison {
  std::vector<FrameSummary> framesA, framesB;
  MetricsOverall a, b;
  bool perCenter = false;  // same number of centers
  // Per metric present in both: per center, mean over frames of |value|, in A and in B.
  std::array<std::vector<float>, kCenterMetricCount> centerMeanA, centerMeanB;
  std::vector<CenterMetric> metrics;  // present in both
};

// The `count` centers whose mean magnitude of `metric` changed most (|B − A|, ties: lower
// index), most first; empty without per-center figures.
std::vector<int> mostChangedCenters(const MetricsComparison& c, CenterMetric metric, size_t count);

// Throws Error when the frame counts differ.
MetricsComparison compareMetrics(const CenterMetricsTable& a, const CenterMetricsTable& b);

// {"frames", "centers_a", "centers_b", "per_center": bool,
//  "overall": {"<key>": {"a": {mean, max}, "b": {…}, "mean_change"}, "dfu": …, …},
//  "per_frame": [{"frame", "dfu": [a, b], "centers_outside": [a, b],
//                 "<key>": {"mean": [a, b], "max": [a, b]}}, …],
//  "centers": {"<key>": {"change": [B − A per center], "most_changed": [{center, a, b}]}}}
// ("centers" only when per_center is true).
nlohmann::json comparisonJson(const MetricsComparison& c, size_t mostChanged = 10);

}  // namespace tvm
