#pragma once
// The per-center, per-frame tracking metrics a QA reviewer colours centers by, plots and ranks
// (issue 15): what each one is called in files and on screen, its unit and a one-line
// explanation, so the CLI's text, JSON and CSV, the HTML report and the workstation use one
// wording.
#include <array>
#include <string_view>

#include "pipeline/model/enum_names.h"

namespace tvm {

enum class CenterMetric {
  Uniformity,        // cell volume against the frame's mean cell volume
  Outside,           // the center lies outside the volume (1) or inside (0)
  KabschRmsd,        // residual of the rigid fit of its neighbourhood from the previous frame
  Irregularity,      // distance to its nearest center against the frame's mean
  Smoothness,        // second difference of its trajectory (jitter)
  PcaResidual,       // what the trajectories' first principal components leave of it
  CellVolumeDrift,   // its share of the volume against its frame-0 share
  GroundTruthError,  // distance from where the ground truth puts it (with a ground truth)
};
inline constexpr int kCenterMetricCount = 8;
inline constexpr std::array<CenterMetric, kCenterMetricCount> kCenterMetrics = {
    CenterMetric::Uniformity,      CenterMetric::Outside,         CenterMetric::KabschRmsd,
    CenterMetric::Irregularity,    CenterMetric::Smoothness,      CenterMetric::PcaResidual,
    CenterMetric::CellVolumeDrift, CenterMetric::GroundTruthError};

// How a metric's values read.
enum class MetricUnit {
  Ratio,     // relative, signed: 0 is ideal, −0.5 half the reference, +1 twice it
  Flag,      // 0 or 1
  Distance,  // world units (reports divide by the mean center spacing)
};

struct CenterMetricInfo {
  CenterMetric metric;
  std::string_view key;          // JSON / CSV / file name: "cell_volume_drift"
  std::string_view label;        // short, for a column or an axis: "cell-volume drift"
  std::string_view explanation;  // one line for a legend, a tooltip or a footnote
  MetricUnit unit;
};

const CenterMetricInfo& info(CenterMetric metric);
// The keys, for parsing a metric named on a command line or in a file.
const EnumNames<CenterMetric>& centerMetricNames();

inline int index(CenterMetric metric) {
  return static_cast<int>(metric);
}

}  // namespace tvm
