#pragma once
// Every per-center, per-frame metric of a tracked sequence (center_metric.h) in one table, the
// form the CLI's report and the workstation's Inspect mode read: values(metric) is F × K,
// frame-major, so one frame's K values (a colouring) are contiguous. Float: a colour or a plot
// needs no more, and 250 frames × 4000 centers × 8 metrics stay at 32 MB.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "pipeline/quality/center_metric.h"

namespace tvm {

class CenterMetricsTable {
 public:
  CenterMetricsTable() = default;
  CenterMetricsTable(int frames, int centers);

  int frames() const { return frames_; }
  int centers() const { return centers_; }

  // A metric is there once add() made room for it (ground truth only with a truth).
  bool has(CenterMetric m) const { return !values_[static_cast<size_t>(m)].empty(); }
  std::vector<CenterMetric> available() const;
  // Makes room for `m` (zeros), if not there yet.
  void add(CenterMetric m);

  std::span<const float> values(CenterMetric m) const { return values_[static_cast<size_t>(m)]; }
  std::span<float> values(CenterMetric m) { return values_[static_cast<size_t>(m)]; }
  std::span<const float> frame(CenterMetric m, int f) const {
    return values(m).subspan(static_cast<size_t>(f) * centers_, static_cast<size_t>(centers_));
  }
  std::span<float> frame(CenterMetric m, int f) {
    return values(m).subspan(static_cast<size_t>(f) * centers_, static_cast<size_t>(centers_));
  }
  float at(CenterMetric m, int f, int i) const {
    return values_[static_cast<size_t>(m)][static_cast<size_t>(f) * centers_ + i];
  }

  // Voxels of every center's cell, F × K like the values, and of every frame.
  std::vector<int32_t> cellVoxels;
  std::vector<int64_t> frameVoxels;

  // What the values are measured against.
  double meanSpacing = 0;  // mean nearest-center distance in frame 0 (world units)
  double voxelSize = 0;    // frame 0's
  int pcaComponents = 0;
  int rigidityNeighbours = 0;
  double pcaEnergy = 0, pcaResidualEnergy = 0;  // ‖X‖² and ‖X − X̂‖² (pca_residual.h)
  double pcaPercent() const { return pcaEnergy > 0 ? 100.0 * pcaResidualEnergy / pcaEnergy : 0.0; }

  bool operator==(const CenterMetricsTable&) const = default;

 private:
  int frames_ = 0, centers_ = 0;
  std::array<std::vector<float>, kCenterMetricCount> values_;
};

}  // namespace tvm
