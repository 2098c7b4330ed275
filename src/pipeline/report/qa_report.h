#pragma once
// The QA report (`tvm inspect --report out.html`, later the workstation's File > Export QA
// report…): ONE self-contained HTML file — inline CSS, inline SVG plots (svg_plot.h), tables,
// thumbnails as data: URIs — that needs no network. Every figure it prints carries the JSON
// pointer of the same figure in `tvm inspect --json`'s output (data-json) and its full value
// (data-value), so a test can check the two agree. The review section shows review.json as it
// is, or says there is none: nothing in it is made up.
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/quality/center_metrics_table.h"
#include "pipeline/quality/frame_summary.h"
#include "pipeline/quality/metrics_comparison.h"
#include "pipeline/quality/review_file.h"
#include "pipeline/quality/worst_centers.h"

namespace tvm::qareport {

// One line of the overall table: `value` is what --json holds at `jsonPointer`, shown as
// value × displayScale (e.g. a distance in mean center spacings).
struct Figure {
  std::string label;
  double value = 0;
  std::string jsonPointer;
  std::string explanation;
  double displayScale = 1;
  std::string displayUnit = {};
};

struct Thumbnail {
  int frame = 0;
  std::string png;      // the image's bytes
  std::string caption;  // e.g. "frame 17: centers 3, 90 marked (kabsch_rmsd)"
};

struct QaReportInput {
  std::string title;  // the sequence's name
  std::string folder, generatedAt, version;
  std::vector<std::pair<std::string, std::string>> facts;  // frames, centers, grid, …
  std::vector<Figure> overall;
  const CenterMetricsTable* table = nullptr;
  std::vector<FrameSummary> frames;
  MetricsOverall summary;
  std::string metricsPointer = "/center_metrics";  // where centerMetricsJson sits in --json
  CenterMetric histogramMetric = CenterMetric::KabschRmsd;
  double threshold = 0;  // in the metric's own units
  size_t worstCount = 10;
  double distanceScale = 1;  // distances are shown × this (1 / mean spacing)
  nlohmann::json tracking;   // tracking.json, or null
  std::optional<Review> review;
  std::string reviewNote;  // why there is no review (no file, or the error reading it)
  std::vector<Thumbnail> thumbnails;
  std::string thumbnailsNote;  // why there are none, or fewer
  const MetricsComparison* comparison = nullptr;
  std::string comparedName;
  std::string comparisonPointer = "/compare";
};

std::string qaReportHtml(const QaReportInput& input);

// Base64 of bytes (for data: URIs).
std::string base64(std::string_view bytes);

}  // namespace tvm::qareport
