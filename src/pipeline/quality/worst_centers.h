#pragma once
// The outliers table: for a metric, every center's worst frame (largest |value|) and the
// centers ranked by it, worst first — the rows a reviewer jumps from to a center and a frame.
#include <cstddef>
#include <vector>

#include "pipeline/quality/center_metrics_table.h"

namespace tvm {

struct WorstCenter {
  int center = 0;
  CenterMetric metric = CenterMetric::Uniformity;
  int frame = 0;    // the frame of its worst value (the first of equals)
  float value = 0;  // signed, as in the table
  float magnitude = 0;
  int framesAbove = 0;  // frames whose |value| exceeds the threshold given (0 without one)
};

// One row per center, in center order. `threshold` < 0: framesAbove is not counted.
std::vector<WorstCenter> centerWorst(const CenterMetricsTable& table, CenterMetric metric,
                                     float threshold = -1);

// The `count` centers with the largest worst magnitude, worst first (ties: lower index first).
// Empty when the table lacks the metric.
std::vector<WorstCenter> worstCenters(const CenterMetricsTable& table, CenterMetric metric,
                                      size_t count, float threshold = -1);

// The q-quantile (0 … 1) of the centers' worst magnitudes: the report's default threshold
// (q = 0.95) and a colour range's top for the workstation. 0 without the metric.
float worstQuantile(const CenterMetricsTable& table, CenterMetric metric, double q);

}  // namespace tvm
