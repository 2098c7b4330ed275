#include "pipeline/quality/worst_centers.h"

#include <algorithm>
#include <cmath>

namespace tvm {

std::vector<WorstCenter> centerWorst(const CenterMetricsTable& table, CenterMetric metric,
                                     float threshold) {
  std::vector<WorstCenter> out;
  if (!table.has(metric)) return out;
  const int F = table.frames(), K = table.centers();
  out.resize(static_cast<size_t>(K));
  for (int i = 0; i < K; ++i)
    out[i] = {i, metric, 0, table.at(metric, 0, i), std::abs(table.at(metric, 0, i)), 0};
  for (int f = 0; f < F; ++f) {
    const auto values = table.frame(metric, f);
    for (int i = 0; i < K; ++i) {
      const float a = std::abs(values[i]);
      if (a > out[i].magnitude) out[i].frame = f, out[i].value = values[i], out[i].magnitude = a;
      if (threshold >= 0 && a > threshold) ++out[i].framesAbove;
    }
  }
  return out;
}

std::vector<WorstCenter> worstCenters(const CenterMetricsTable& table, CenterMetric metric,
                                      size_t count, float threshold) {
  std::vector<WorstCenter> rows = centerWorst(table, metric, threshold);
  const auto worse = [](const WorstCenter& a, const WorstCenter& b) {
    return a.magnitude != b.magnitude ? a.magnitude > b.magnitude : a.center < b.center;
  };
  count = std::min(count, rows.size());
  std::partial_sort(rows.begin(), rows.begin() + static_cast<std::ptrdiff_t>(count), rows.end(),
                    worse);
  rows.resize(count);
  return rows;
}

float worstQuantile(const CenterMetricsTable& table, CenterMetric metric, double q) {
  std::vector<float> worst;
  for (const WorstCenter& w : centerWorst(table, metric))
    worst.push_back(w.magnitude);
  if (worst.empty()) return 0;
  const size_t at =
      static_cast<size_t>(std::clamp(q, 0.0, 1.0) * static_cast<double>(worst.size() - 1));
  std::nth_element(worst.begin(), worst.begin() + static_cast<std::ptrdiff_t>(at), worst.end());
  return worst[at];
}

}  // namespace tvm
