#pragma once
// File > Export QA report…: the same self-contained HTML as `tvm inspect --report`
// (pipeline/report/qa_report.h) from what the Inspect mode measured and the review it holds.
// Its figures point into `tvm inspect --json`'s center_metrics object (the one the report
// generator's tables use); the overall rows are the metrics table's (DFU, centers outside and
// each metric's worst), not the sequence-wide figures only the CLI measures.
#include <filesystem>
#include <string>

#include "app/gui/inspect/inspect_measurement.h"
#include "pipeline/quality/review_file.h"

namespace tvm {

struct QaExportRequest {
  std::string folder;
  CenterMetric metric = CenterMetric::KabschRmsd;
  double threshold = 0;  // in the metric's units
  int thumbnails = 3;
};

std::string qaReportHtmlFor(const Sequence& sequence, const InspectMeasurement& measured,
                            const Review& review, const QaExportRequest& request);
// Written atomically; throws Error naming the file.
void exportQaReport(const std::filesystem::path& out, const Sequence& sequence,
                    const InspectMeasurement& measured, const Review& review,
                    const QaExportRequest& request);

}  // namespace tvm
