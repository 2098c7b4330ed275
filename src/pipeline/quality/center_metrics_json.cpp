#include "pipeline/quality/center_metrics_json.h"

namespace tvm {

std::string_view unitName(MetricUnit unit) {
  switch (unit) {
    case MetricUnit::Ratio:
      return "ratio";
    case MetricUnit::Flag:
      return "flag";
    case MetricUnit::Distance:
      return "distance";
  }
  return "";
}

namespace {

nlohmann::json summaryJson(const MetricSummary& s) {
  return {{"mean", s.mean}, {"rms", s.rms}, {"max", s.max}, {"max_center", s.maxCenter}};
}

}  // namespace

nlohmann::json centerMetricsJson(const CenterMetricsTable& table,
                                 const std::vector<FrameSummary>& frames,
                                 const MetricsOverall& summary, size_t worstCount) {
  nlohmann::json metrics = nlohmann::json::array();
  nlohmann::json overall = {
      {"dfu", {{"mean", summary.meanDfu}, {"max", summary.maxDfu}}},
      {"centers_outside", {{"max", summary.maxOutside}, {"total", summary.totalOutside}}}};
  nlohmann::json worst = nlohmann::json::object();
  for (CenterMetric m : table.available()) {
    const CenterMetricInfo& i = info(m);
    metrics.push_back({{"key", i.key},
                       {"label", i.label},
                       {"unit", unitName(i.unit)},
                       {"explanation", i.explanation}});
    nlohmann::json o = summaryJson(summary[m]);
    o["max_frame"] = summary.maxFrame[index(m)];
    overall[std::string(i.key)] = o;
    nlohmann::json rows = nlohmann::json::array();
    for (const WorstCenter& w : worstCenters(table, m, worstCount))
      rows.push_back({{"center", w.center}, {"frame", w.frame}, {"value", w.value}});
    worst[std::string(i.key)] = rows;
  }
  int dfuFrame = 0;
  for (size_t f = 0; f < frames.size(); ++f)
    if (frames[f].dfu > frames[dfuFrame].dfu) dfuFrame = static_cast<int>(f);
  overall["dfu"]["max_frame"] = dfuFrame;
  nlohmann::json perFrame = nlohmann::json::array();
  for (size_t f = 0; f < frames.size(); ++f) {
    nlohmann::json row = {{"frame", f},
                          {"dfu", frames[f].dfu},
                          {"centers_outside", frames[f].outside},
                          {"voxels", frames[f].voxels}};
    for (CenterMetric m : table.available())
      row[std::string(info(m).key)] = summaryJson(frames[f][m]);
    perFrame.push_back(row);
  }
  return {{"metrics", metrics},
          {"pca_components", table.pcaComponents},
          {"pca_residual_percent", table.pcaPercent()},
          {"rigidity_neighbours", table.rigidityNeighbours},
          {"mean_center_spacing", table.meanSpacing},
          {"overall", overall},
          {"per_frame", perFrame},
          {"worst_centers", worst}};
}

}  // namespace tvm
