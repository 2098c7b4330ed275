#include "pipeline/quality/center_metrics_table.h"

namespace tvm {

CenterMetricsTable::CenterMetricsTable(int frames, int centers)
    : cellVoxels(static_cast<size_t>(frames) * static_cast<size_t>(centers), 0),
      frameVoxels(static_cast<size_t>(frames), 0),
      frames_(frames),
      centers_(centers) {}

std::vector<CenterMetric> CenterMetricsTable::available() const {
  std::vector<CenterMetric> out;
  for (CenterMetric m : kCenterMetrics)
    if (has(m)) out.push_back(m);
  return out;
}

void CenterMetricsTable::add(CenterMetric m) {
  auto& v = values_[static_cast<size_t>(m)];
  if (v.empty()) v.assign(static_cast<size_t>(frames_) * static_cast<size_t>(centers_), 0.0f);
}

}  // namespace tvm
