#pragma once
// `tvm inspect --report out.html`: the QA report (pipeline/report/qa_report.h) of what the
// command measured, with the numbers --json prints (each figure points into it), the
// tracking parameters of tracking.json, the review in review.json when there is one, and
// thumbnails of the worst frames drawn by the report's own renderer with the outliers marked.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "app/cli/inspect_compare.h"
#include "app/cli/inspect_metrics.h"
#include "pipeline/quality/tracking_quality.h"

namespace tvm::cli {

struct ReportRequest {
  std::filesystem::path out;
  std::filesystem::path review;  // empty: <sequence>/review.json
  CenterMetric metric = CenterMetric::KabschRmsd;
  std::optional<double> threshold;  // default: the 95th percentile of the centers' worst
  int thumbnails = 3;
  int worstCount = 10;  // worst centers per metric
};

// `json` is --json's document for the same run. Written atomically; throws Error naming the
// file. Warnings (an unreadable review.json) go to stderr.
void writeInspectReport(const ReportRequest& request, const Sequence& sequence,
                        const std::string& folder, const nlohmann::json& json,
                        const nlohmann::json& trackingJson, const SequenceQuality& quality,
                        const InspectMetrics& metrics, const InspectComparison* comparison);

}  // namespace tvm::cli
