#include "app/gui/inspect/qa_report_export.h"

#include <algorithm>

#include "pipeline/formats/atomic_file.h"
#include "pipeline/quality/frame_figure_words.h"
#include "pipeline/report/qa_report.h"
#include "pipeline/report/svg_plot.h"
#include "pipeline/report/worst_frame_thumbnails.h"
#include "tvm_version.h"

namespace tvm {

namespace {

std::vector<qareport::Figure> overallFigures(const InspectMeasurement& m) {
  const MetricsOverall& s = m.summary;
  const double spacing = m.table.meanSpacing > 0 ? m.table.meanSpacing : 1.0;
  std::vector<qareport::Figure> f = {
      {"DFU mean", s.meanDfu, "/center_metrics/overall/dfu/mean", std::string(words::kDfu)},
      {"DFU max", s.maxDfu, "/center_metrics/overall/dfu/max", "the worst frame's DFU"},
      {"centers outside, worst frame", static_cast<double>(s.maxOutside),
       "/center_metrics/overall/centers_outside/max", std::string(words::kCentersOutside)},
      {"center-frames outside", static_cast<double>(s.totalOutside),
       "/center_metrics/overall/centers_outside/total", "centers outside, summed over frames"}};
  for (CenterMetric metric : m.table.available()) {
    const CenterMetricInfo& i = info(metric);
    const bool distance = i.unit == MetricUnit::Distance;
    f.push_back({std::string(i.label) + ": worst", s[metric].max,
                 "/center_metrics/overall/" + std::string(i.key) + "/max",
                 "the largest magnitude of any center in any frame: " + std::string(i.explanation),
                 distance ? 1 / spacing : 1.0, distance ? "mean spacings" : ""});
  }
  return f;
}

// The frames with the largest worst value of the metric, marked where it exceeds `limit`.
}  // namespace

std::string qaReportHtmlFor(const Sequence& sequence, const InspectMeasurement& m,
                            const Review& review, const QaExportRequest& r) {
  qareport::QaReportInput in;
  in.title = sequence.name;
  in.folder = r.folder;
  in.generatedAt = utcTimestamp();
  in.version = TVM_VERSION;
  in.facts = {{"frames", std::to_string(sequence.frameCount())},
              {"centers per frame", std::to_string(sequence.centersPerFrame())},
              {"grid", std::to_string(m.voxelizer.resolution) + " (" + m.gridFrom + ")"},
              {"voxel size", qareport::formatNumber(m.table.voxelSize)},
              {"mean center spacing", qareport::formatNumber(m.table.meanSpacing)},
              {"exported from", "the workstation's Inspect mode"}};
  in.overall = overallFigures(m);
  in.table = &m.table;
  in.frames = m.frames;
  in.summary = m.summary;
  in.histogramMetric = r.metric;
  in.threshold = r.threshold;
  in.distanceScale = m.table.meanSpacing > 0 ? 1 / m.table.meanSpacing : 1.0;
  in.tracking = m.tracking;
  in.review = review;
  in.thumbnails = qareport::worstFrameThumbnails(sequence, m.table, m.frames, r.metric, r.threshold,
                                                 r.thumbnails);
  in.thumbnailsNote = "The " + std::to_string(in.thumbnails.size()) + " frames with the largest " +
                      std::string(info(r.metric).label) +
                      ", seen from the front (looking down −z, y up); red rings: the centers "
                      "beyond the threshold, drawn over the surface.";
  return qareport::qaReportHtml(in);
}

void exportQaReport(const std::filesystem::path& out, const Sequence& sequence,
                    const InspectMeasurement& measured, const Review& review,
                    const QaExportRequest& request) {
  writeFileAtomically(out, qaReportHtmlFor(sequence, measured, review, request));
}

}  // namespace tvm
