#include "pipeline/quality/frame_summary.h"

#include <algorithm>
#include <cmath>

namespace tvm {

std::vector<FrameSummary> summarizeFrames(const CenterMetricsTable& table) {
  const int F = table.frames(), K = table.centers();
  std::vector<FrameSummary> out(static_cast<size_t>(F));
  for (int f = 0; f < F; ++f) {
    FrameSummary& s = out[f];
    s.voxels = table.frameVoxels.empty() ? 0 : table.frameVoxels[f];
    for (CenterMetric m : table.available()) {
      MetricSummary& x = s.metrics[index(m)];
      double sum = 0, squares = 0;
      for (int i = 0; i < K; ++i) {
        const double v = table.at(m, f, i), a = std::abs(v);
        sum += a;
        squares += v * v;
        if (a > x.max || x.maxCenter < 0) x.max = a, x.maxCenter = i;
      }
      x.mean = K > 0 ? sum / K : 0.0;
      x.rms = K > 0 ? std::sqrt(squares / K) : 0.0;
    }
    s.dfu = s[CenterMetric::Uniformity].rms;
    s.outside = static_cast<int>(std::lround(s[CenterMetric::Outside].mean * K));
  }
  return out;
}

MetricsOverall summarizeSequence(const CenterMetricsTable& table,
                                 const std::vector<FrameSummary>& frames) {
  MetricsOverall s;
  const double F = static_cast<double>(std::max<size_t>(1, frames.size()));
  for (CenterMetric m : table.available()) {
    MetricSummary& x = s.metrics[index(m)];
    double squares = 0;
    for (size_t f = 0; f < frames.size(); ++f) {
      const MetricSummary& y = frames[f][m];
      x.mean += y.mean / F;
      squares += y.rms * y.rms / F;
      if (y.max > x.max || x.maxCenter < 0)
        x.max = y.max, x.maxCenter = y.maxCenter, s.maxFrame[index(m)] = static_cast<int>(f);
    }
    x.rms = std::sqrt(squares);
  }
  for (const FrameSummary& f : frames) {
    s.meanDfu += f.dfu / F;
    s.maxDfu = std::max(s.maxDfu, f.dfu);
    s.maxOutside = std::max(s.maxOutside, f.outside);
    s.totalOutside += f.outside;
  }
  return s;
}

}  // namespace tvm
