#include "pipeline/quality/metrics_comparison.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "pipeline/model/error.h"

namespace tvm {

namespace {

std::vector<float> centerMeans(const CenterMetricsTable& t, CenterMetric m) {
  std::vector<double> sum(static_cast<size_t>(t.centers()), 0.0);
  for (int f = 0; f < t.frames(); ++f) {
    const auto v = t.frame(m, f);
    for (int i = 0; i < t.centers(); ++i)
      sum[i] += std::abs(v[i]);
  }
  std::vector<float> out(sum.size());
  for (size_t i = 0; i < sum.size(); ++i)
    out[i] = static_cast<float>(sum[i] / std::max(1, t.frames()));
  return out;
}

}  // namespace

std::vector<int> mostChangedCenters(const MetricsComparison& c, CenterMetric metric, size_t count) {
  const auto &a = c.centerMeanA[index(metric)], &b = c.centerMeanB[index(metric)];
  if (!c.perCenter || a.empty()) return {};
  std::vector<int> order(a.size());
  std::iota(order.begin(), order.end(), 0);
  const size_t n = std::min(count, order.size());
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(n), order.end(),
                    [&](int x, int y) {
                      const float dx = std::abs(b[x] - a[x]), dy = std::abs(b[y] - a[y]);
                      return dx != dy ? dx > dy : x < y;
                    });
  order.resize(n);
  return order;
}

MetricsComparison compareMetrics(const CenterMetricsTable& a, const CenterMetricsTable& b) {
  if (a.frames() != b.frames())
    throw Error("compare: the trackings have " + std::to_string(a.frames()) + " and " +
                std::to_string(b.frames()) + " frames (expected the same meshes)");
  MetricsComparison c;
  c.framesA = summarizeFrames(a);
  c.framesB = summarizeFrames(b);
  c.a = summarizeSequence(a, c.framesA);
  c.b = summarizeSequence(b, c.framesB);
  c.perCenter = a.centers() == b.centers();
  for (CenterMetric m : kCenterMetrics)
    if (a.has(m) && b.has(m)) {
      c.metrics.push_back(m);
      if (!c.perCenter) continue;
      c.centerMeanA[index(m)] = centerMeans(a, m);
      c.centerMeanB[index(m)] = centerMeans(b, m);
    }
  return c;
}

nlohmann::json comparisonJson(const MetricsComparison& c, size_t mostChanged) {
  const auto pair = [](double x, double y) { return nlohmann::json::array({x, y}); };
  nlohmann::json overall = {
      {"dfu", {{"mean", pair(c.a.meanDfu, c.b.meanDfu)}, {"max", pair(c.a.maxDfu, c.b.maxDfu)}}},
      {"centers_outside",
       {{"max", pair(c.a.maxOutside, c.b.maxOutside)},
        {"total",
         pair(static_cast<double>(c.a.totalOutside), static_cast<double>(c.b.totalOutside))}}}};
  for (CenterMetric m : c.metrics) {
    const std::string key(info(m).key);
    overall[key] = {{"mean", pair(c.a[m].mean, c.b[m].mean)},
                    {"max", pair(c.a[m].max, c.b[m].max)},
                    {"mean_change", c.b[m].mean - c.a[m].mean}};
  }
  nlohmann::json perFrame = nlohmann::json::array();
  for (size_t f = 0; f < c.framesA.size(); ++f) {
    const FrameSummary &x = c.framesA[f], &y = c.framesB[f];
    nlohmann::json row = {
        {"frame", f}, {"dfu", pair(x.dfu, y.dfu)}, {"centers_outside", pair(x.outside, y.outside)}};
    for (CenterMetric m : c.metrics)
      row[std::string(info(m).key)] = {{"mean", pair(x[m].mean, y[m].mean)},
                                       {"max", pair(x[m].max, y[m].max)}};
    perFrame.push_back(row);
  }
  nlohmann::json out = {{"frames", c.framesA.size()},
                        {"per_center", c.perCenter},
                        {"overall", overall},
                        {"per_frame", perFrame}};
  if (!c.perCenter) return out;
  nlohmann::json centers = nlohmann::json::object();
  for (CenterMetric m : c.metrics) {
    const auto &a = c.centerMeanA[index(m)], &b = c.centerMeanB[index(m)];
    std::vector<float> change(a.size());
    for (size_t i = 0; i < a.size(); ++i)
      change[i] = b[i] - a[i];
    const std::vector<int> order = mostChangedCenters(c, m, mostChanged);
    const size_t n = order.size();
    nlohmann::json most = nlohmann::json::array();
    for (size_t k = 0; k < n; ++k)
      most.push_back({{"center", order[k]}, {"a", a[order[k]]}, {"b", b[order[k]]}});
    centers[std::string(info(m).key)] = {{"change", change}, {"most_changed", most}};
  }
  out["centers"] = centers;
  return out;
}

}  // namespace tvm
