#pragma once
// Per-frame figures of the metrics table, the rows of the report's plots and of `tvm inspect
// --json`'s center_metrics.per_frame: DFU, centers outside, and each metric's mean, RMS and
// largest magnitude with the center that has it. Magnitudes, as the ratios are signed (a mean
// of the signed uniformity residual would be 0 by definition); the RMS of the uniformity
// residual is the frame's DFU and that of the spacing irregularity is its irregularity.
#include <array>
#include <cstdint>
#include <vector>

#include "pipeline/quality/center_metrics_table.h"

namespace tvm {

struct MetricSummary {
  double mean = 0;     // mean |value| over the centers
  double rms = 0;      // sqrt(mean value²)
  double max = 0;      // largest |value|
  int maxCenter = -1;  // the center that has it (the lowest index of equals); −1 when absent
};

struct FrameSummary {
  double dfu = 0;   // RMS of the uniformity residual: std / mean of the cells' voxel counts
  int outside = 0;  // centers outside the volume
  int64_t voxels = 0;
  std::array<MetricSummary, kCenterMetricCount> metrics{};  // by index(metric); zeros if absent
  const MetricSummary& operator[](CenterMetric m) const { return metrics[index(m)]; }
};

std::vector<FrameSummary> summarizeFrames(const CenterMetricsTable& table);

// Over all frames and centers, the same figures (max: the worst value anywhere).
struct MetricsOverall {
  double meanDfu = 0, maxDfu = 0;
  int maxOutside = 0;
  int64_t totalOutside = 0;                                 // center-frames outside
  std::array<MetricSummary, kCenterMetricCount> metrics{};  // maxCenter: of the worst value
  std::array<int, kCenterMetricCount> maxFrame{};           // the frame of the worst value
  const MetricSummary& operator[](CenterMetric m) const { return metrics[index(m)]; }
};

MetricsOverall summarizeSequence(const CenterMetricsTable& table,
                                 const std::vector<FrameSummary>& frames);

}  // namespace tvm
