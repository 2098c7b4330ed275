#include "app/cli/inspect_report.h"

#include <algorithm>
#include <iostream>

#include "pipeline/formats/atomic_file.h"
#include "pipeline/model/error.h"
#include "pipeline/quality/worst_centers.h"
#include "pipeline/report/qa_report.h"
#include "pipeline/report/svg_plot.h"
#include "pipeline/report/worst_frame_thumbnails.h"
#include "tvm_version.h"

namespace tvm::cli {

namespace {

namespace fs = std::filesystem;

double threshold(const ReportRequest& r, const InspectMetrics& m) {
  return r.threshold ? *r.threshold : worstQuantile(m.table, r.metric, 0.95);
}

std::vector<qareport::Figure> overallFigures(const nlohmann::json& j, const SequenceQuality& q,
                                             const InspectMetrics& m) {
  const double spacing = q.meanSpacing > 0 ? q.meanSpacing : 1.0;
  std::vector<qareport::Figure> f = {
      {"DFU mean", j["dfu"]["mean"], "/dfu/mean",
       "deviation from uniformity: std / mean of the cells' voxel counts, mean over frames"},
      {"DFU max", j["dfu"]["max"], "/dfu/max", "the worst frame's DFU"},
      {"centers outside, worst frame", j["centers_outside"]["max"], "/centers_outside/max",
       "centers whose voxel is not inside the volume, in the frame with most"},
      {"center-frames outside", j["centers_outside"]["total"], "/centers_outside/total",
       "centers outside, summed over frames"},
      {"PCA compactness (%)", j["pca_compactness"]["percent"], "/pca_compactness/percent",
       "% of the trajectories' energy beyond the first " + std::to_string(q.pcaComponents) +
           " principal components (0: a motion of that many modes; jitter raises it)"},
      {"irregularity", j["irregularity"], "/irregularity",
       "std / mean of each center's RMS distance to its nearest other trajectory"},
      {"cell-volume drift RMS", j["cell_volume_drift"]["rms"], "/cell_volume_drift/rms",
       "RMS of (cell's volume share / its frame-0 share − 1): cells changing size, not "
       "centers moving"},
      {"Kabsch RMSD RMS", j["kabsch_rmsd"]["rms"], "/kabsch_rmsd/rms",
       "RMS residual of the neighbourhoods' rigid fits frame to frame", 1 / spacing,
       "mean spacings"}};
  for (qareport::Figure& x : f)
    if (x.displayScale == 0) x.displayScale = 1;
  if (j.contains("ground_truth"))
    f.push_back({"ground-truth MSE, mean", j["ground_truth"]["mse_mean"], "/ground_truth/mse_mean",
                 "mean squared distance from where the skeleton carries frame 0's centers",
                 1 / (spacing * spacing), "squared spacings"});
  for (CenterMetric metric : m.table.available()) {
    const std::string key(info(metric).key);
    const bool distance = info(metric).unit == MetricUnit::Distance;
    f.push_back({std::string(info(metric).label) + ": worst", m.summary[metric].max,
                 "/center_metrics/overall/" + key + "/max",
                 "the largest magnitude of any center in any frame: " +
                     std::string(info(metric).explanation),
                 distance ? 1 / spacing : 1.0, distance ? "mean spacings" : ""});
  }
  return f;
}

}  // namespace

void writeInspectReport(const ReportRequest& r, const Sequence& sequence, const std::string& folder,
                        const nlohmann::json& json, const nlohmann::json& trackingJson,
                        const SequenceQuality& quality, const InspectMetrics& metrics,
                        const InspectComparison* comparison) {
  if (!metrics.table.has(r.metric))
    throw Error("inspect: --report-metric " + std::string(info(r.metric).key) + ": not measured " +
                "here (ground_truth_error needs a ground truth or --truth-centers)");
  qareport::QaReportInput in;
  in.title = sequence.name;
  in.folder = fs::absolute(folder).string();
  in.generatedAt = utcTimestamp();
  in.version = TVM_VERSION;
  in.facts = {{"frames", std::to_string(sequence.frameCount())},
              {"centers per frame", std::to_string(sequence.centersPerFrame())},
              {"grid", json["grid"].dump() + " (" + json["grid_from"].get<std::string>() + ")"},
              {"voxel size", qareport::formatNumber(quality.voxelSize)},
              {"mean center spacing", qareport::formatNumber(quality.meanSpacing)}};
  in.overall = overallFigures(json, quality, metrics);
  in.table = &metrics.table;
  in.frames = metrics.frames;
  in.summary = metrics.summary;
  in.histogramMetric = r.metric;
  in.threshold = threshold(r, metrics);
  in.worstCount = static_cast<size_t>(std::max(0, r.worstCount));
  in.distanceScale = quality.meanSpacing > 0 ? 1 / quality.meanSpacing : 1.0;
  in.tracking = trackingJson;
  const fs::path reviewFile = r.review.empty() ? fs::path(folder) / "review.json" : r.review;
  if (fs::exists(reviewFile)) {
    try {
      in.review = readReviewFile(reviewFile);
    } catch (const Error& e) {
      in.reviewNote = std::string("review.json could not be read: ") + e.what();
      std::cerr << "warning: " << e.what() << "\n";
    }
  } else {
    in.reviewNote = "No review yet: " + reviewFile.string() +
                    " does not exist (the workstation's Inspect mode writes it).";
  }
  in.thumbnails = qareport::worstFrameThumbnails(sequence, metrics.table, metrics.frames, r.metric,
                                                 in.threshold, r.thumbnails);
  in.thumbnailsNote = "The " + std::to_string(in.thumbnails.size()) + " frames with the worst " +
                      std::string(info(in.histogramMetric).label) +
                      " (most centers beyond the threshold first), seen from the front (looking "
                      "down −z, y up); red rings: the centers beyond the threshold, drawn over the "
                      "surface.";
  if (comparison) {
    in.comparison = &comparison->comparison;
    in.comparedName = comparison->folder;
  }
  writeFileAtomically(r.out, qareport::qaReportHtml(in));
}

}  // namespace tvm::cli
