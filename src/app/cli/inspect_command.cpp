// `tvm inspect <seq> [--json|--csv]`: tracking-quality report of a tracked sequence, overall,
// per frame and per center: DFU, centers outside the volume, PCA compactness, irregularity,
// cell-volume drift, Kabsch RMSD of neighbourhoods, and against a generated sample's ground
// truth the centers' drift (MSE) and transform error. The grid is the one the sequence was
// tracked on (its tracking.json) unless --grid or --inside say otherwise, else tvm track's
// default. When tracking.json shows frames that stopped at the iteration cap before
// converging, a warning on stderr says which (convergence_report.h). Also the per-center,
// per-frame metrics (inspect_metrics.h), --compare with another tracking of the same meshes
// (inspect_compare.h) and --report out.html (inspect_report.h).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numeric>
#include <optional>
#include <sstream>

#include "app/cli/commands.h"
#include "app/cli/enum_option.h"
#include "app/cli/inspect_compare.h"
#include "app/cli/inspect_metrics.h"
#include "app/cli/inspect_report.h"
#include "app/cli/inspect_truth.h"
#include "app/cli/progress_bar.h"
#include "pipeline/formats/json_integer.h"
#include "pipeline/formats/sequence_loader.h"
#include "pipeline/model/error.h"
#include "pipeline/quality/center_metrics_json.h"
#include "pipeline/quality/tracking_quality.h"
#include "pipeline/synth/ground_truth_file.h"
#include "pipeline/track/convergence_report.h"
#include "pipeline/track/tracking_settings.h"
#include "pipeline/track/voxel_grids_file.h"

namespace tvm::cli {

namespace {

namespace fs = std::filesystem;

struct InspectArguments {
  std::string sequence;
  std::string inside = enumDefault(insideTestNames(), VoxelizerOptions{}.insideTest);
  std::string groundTruth;
  std::string truthCenters, truthSurface;
  VoxelizerOptions voxelizer;
  QualityOptions quality;
  bool json = false;
  bool csv = false;
  bool quiet = false;
  bool explain = false;
  std::string compare;
  std::string metricsCache, voxelCache;
  std::string reportMetric = std::string(info(CenterMetric::KabschRmsd).key);
  ReportRequest report;
  std::string reportOut, reviewFile;
  CLI::Option* thresholdOption = nullptr;
  double threshold = 0;
  CLI::Option* gridOption = nullptr;
  CLI::Option* insideOption = nullptr;
};

// The sequence's tracking.json, or null when it has none.
nlohmann::json readTrackingJson(const InspectArguments& a) {
  const fs::path file = fs::path(a.sequence) / "tracking.json";
  if (!fs::exists(file)) return nullptr;
  std::ifstream in(file);
  nlohmann::json json = nlohmann::json::parse(in, nullptr, false);
  if (json.is_discarded()) throw Error("inspect: " + file.string() + ": not valid JSON");
  return json;
}

// Takes the voxelization of tracking.json for whatever the command line left unset, so the
// cells are the tracker's. Returns where the grid came from.
std::string voxelizationFromTrackingJson(InspectArguments& a, const nlohmann::json& json) {
  const fs::path file = fs::path(a.sequence) / "tracking.json";
  const bool gridGiven = a.gridOption->count() > 0, insideGiven = a.insideOption->count() > 0;
  if (json.is_null()) return gridGiven ? "option" : "default";
  try {
    const auto& v = json.at("settings").at("voxelization");
    if (!gridGiven) a.voxelizer.resolution = jsonInteger<int>(v.at("grid"), "grid", 1, kMaxGrid);
    if (!insideGiven) a.inside = v.at("inside_test").get<std::string>();
    a.voxelizer.sequenceVoxelSize = v.at("sequence_voxel_size").get<bool>();
    a.voxelizer.beta = v.at("winding_beta").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw Error("inspect: " + file.string() + ": expected settings.voxelization with grid, " +
                "inside_test, sequence_voxel_size and winding_beta (" + e.what() + ")");
  }
  return gridGiven ? "option" : "tracking.json";
}

// With --ground-truth, or a generated sample's own ground_truth/bones.json.
std::optional<synth::GroundTruth> groundTruthFor(const InspectArguments& a) {
  if (!a.groundTruth.empty()) return synth::readGroundTruth(a.groundTruth);
  if (fs::exists(fs::path(a.sequence) / "ground_truth" / "bones.json"))
    return synth::readGroundTruth(a.sequence);
  return std::nullopt;
}

// The centers with the smallest nearest-trajectory distance, closest first.
std::vector<int> mostIrregular(const SequenceQuality& q, size_t count) {
  std::vector<int> order(q.centers.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
    return q.centers[x].nearestTrajectory < q.centers[y].nearestTrajectory;
  });
  order.resize(std::min(order.size(), count));
  return order;
}

nlohmann::json legendJson(int pcaComponents);

nlohmann::json toJson(const Sequence& sequence, const InspectArguments& a,
                      const std::string& gridSource, const SequenceQuality& q,
                      const std::optional<ConvergenceReport>& convergence) {
  nlohmann::json frames = nlohmann::json::array();
  for (size_t f = 0; f < q.frames.size(); ++f) {
    const FrameQuality& x = q.frames[f];
    nlohmann::json row = {{"frame", f},
                          {"dfu", x.dfu},
                          {"centers_outside", x.outside},
                          {"voxels", x.voxels},
                          {"empty_cells", x.emptyCells},
                          {"cell_volume_drift", x.volumeDrift},
                          {"volume_drift", x.volumeDrift},  // the older key, still written
                          {"kabsch_rmsd", x.kabschRmsd}};
    if (q.hasGroundTruth) row["ground_truth_mse"] = x.groundTruthMse;
    if (q.hasTransformError) row["transform_error"] = x.transformError;
    frames.push_back(row);
  }
  nlohmann::json centers = nlohmann::json::array();
  for (size_t i = 0; i < q.centers.size(); ++i) {
    const CenterQuality& c = q.centers[i];
    nlohmann::json row = {{"center", i},
                          {"nearest_trajectory", c.nearestTrajectory},
                          {"mean_voxels", c.meanVoxels},
                          {"cell_volume_drift", c.volumeDrift},
                          {"volume_drift", c.volumeDrift},
                          {"kabsch_rmsd", c.kabschRmsd},
                          {"frames_outside", c.framesOutside}};
    if (q.hasGroundTruth) row["ground_truth_rmse"] = c.groundTruthRmse;
    if (q.hasTransformError) row["transform_error"] = c.transformError;
    centers.push_back(row);
  }
  nlohmann::json out = {
      {"name", sequence.name},
      {"frames", sequence.frameCount()},
      {"centers_per_frame", sequence.centersPerFrame()},
      {"grid", a.voxelizer.resolution},
      {"grid_from", gridSource},
      {"inside_test", a.inside},
      {"voxel_size", q.voxelSize},
      {"mean_center_spacing", q.meanSpacing},
      {"dfu", {{"mean", q.meanDfu}, {"max", q.maxDfu}}},
      {"centers_outside", {{"max", q.maxOutside}, {"total", q.totalOutside}}},
      {"pca_compactness", {{"components", q.pcaComponents}, {"percent", q.pcaCompactness}}},
      {"irregularity", q.irregularity},
      {"cell_volume_drift", {{"rms", q.volumeDrift}, {"max_frame", q.maxVolumeDrift}}},
      {"volume_drift", {{"rms", q.volumeDrift}, {"max_frame", q.maxVolumeDrift}}},
      {"kabsch_rmsd", {{"rms", q.kabschRmsd}, {"max_frame", q.maxKabschRmsd}}},
      {"per_frame", frames},
      {"per_center", centers}};
  // Present when tracking.json records the run's iterations (absent for other trackers).
  if (convergence) out["convergence"] = toJson(*convergence);
  if (q.hasGroundTruth) {
    out["ground_truth"] = {{"mse_mean", q.groundTruthMse}, {"mse_max", q.maxGroundTruthMse}};
    if (q.hasTransformError) out["ground_truth"]["transform_error_mean"] = q.transformError;
  }
  out["legend"] = legendJson(q.pcaComponents);
  return out;
}

// One line per figure of the overall report, for readers of the JSON.
nlohmann::json legendJson(int pcaComponents) {
  return {{"dfu", "deviation from uniformity: std / mean of the cells' voxel counts in a frame"},
          {"centers_outside", "centers whose voxel is not inside the frame's volume"},
          {"pca_compactness", "percent of the trajectories' energy beyond the first " +
                                  std::to_string(pcaComponents) + " principal components"},
          {"irregularity", "std / mean of the centers' RMS distances to their nearest trajectory"},
          {"cell_volume_drift",
           "RMS of (cell's volume share / its frame-0 share − 1); "
           "volume_drift is the same figure under its older name"},
          {"kabsch_rmsd", "RMS residual of the neighbourhoods' rigid fits from the previous frame"},
          {"mean_center_spacing", "mean nearest-center distance in frame 0 (world units)"},
          {"center_metrics", "per-center, per-frame metrics: see center_metrics.metrics"}};
}

// One table: scope (overall, frame or center), index, then every measure (empty where a
// measure does not apply to the scope or is not available).
void printCsv(const SequenceQuality& q) {
  std::cout << std::setprecision(9);
  std::cout << "scope,index,dfu,centers_outside,cell_volume_drift,kabsch_rmsd,ground_truth_mse,"
               "transform_error,pca_compactness,irregularity,nearest_trajectory,mean_voxels,"
               "frames_outside,ground_truth_rmse\n";
  const auto opt = [](bool available, double v) {
    if (!available) return std::string();
    std::ostringstream s;
    s << std::setprecision(9) << v;
    return s.str();
  };
  std::cout << "overall,," << q.meanDfu << "," << q.totalOutside << "," << q.volumeDrift << ","
            << q.kabschRmsd << "," << opt(q.hasGroundTruth, q.groundTruthMse) << ","
            << opt(q.hasTransformError, q.transformError) << "," << q.pcaCompactness << ","
            << q.irregularity << ",,,,\n";
  for (size_t f = 0; f < q.frames.size(); ++f) {
    const FrameQuality& x = q.frames[f];
    std::cout << "frame," << f << "," << x.dfu << "," << x.outside << "," << x.volumeDrift << ","
              << x.kabschRmsd << "," << opt(q.hasGroundTruth, x.groundTruthMse) << ","
              << opt(q.hasTransformError, x.transformError) << ",,,,,,\n";
  }
  for (size_t i = 0; i < q.centers.size(); ++i) {
    const CenterQuality& c = q.centers[i];
    std::cout << "center," << i << ",,," << c.volumeDrift << "," << c.kabschRmsd << ",,"
              << opt(q.hasTransformError, c.transformError) << ",,," << c.nearestTrajectory << ","
              << c.meanVoxels << "," << c.framesOutside << ","
              << opt(q.hasGroundTruth, c.groundTruthRmse) << "\n";
  }
}

void printText(const Sequence& sequence, const InspectArguments& a, const std::string& gridSource,
               const SequenceQuality& q, const std::optional<ConvergenceReport>& convergence) {
  const auto row = [](std::string_view label, const auto& value) {
    std::cout << std::left << std::setw(28) << label << value << "\n";
  };
  const double s = q.meanSpacing > 0 ? q.meanSpacing : 1.0;
  row("sequence", sequence.name);
  row("frames", sequence.frameCount());
  row("centers per frame", sequence.centersPerFrame());
  row("grid", std::to_string(a.voxelizer.resolution) + " (" + gridSource + ")");
  if (convergence)
    row("frames at iteration cap", convergence->converged()
                                       ? std::string("none")
                                       : formatFrameRanges(convergence->capped) + " (" +
                                             std::to_string(convergence->cappedCount) + " of " +
                                             std::to_string(convergence->trackedFrames) + ")");
  row("voxel size", q.voxelSize);
  row("mean center spacing", q.meanSpacing);
  row("DFU mean", q.meanDfu);
  row("DFU max", q.maxDfu);
  row("centers outside max", q.maxOutside);
  row("centers outside total", q.totalOutside);
  row("PCA compactness: % beyond " + std::to_string(q.pcaComponents) + " components",
      q.pcaCompactness);
  row("irregularity", q.irregularity);
  row("cell-volume drift RMS", q.volumeDrift);
  row("Kabsch RMSD / spacing", q.kabschRmsd / s);
  if (q.hasGroundTruth) {
    row("ground truth RMSE / spacing", std::sqrt(q.groundTruthMse) / s);
    row("ground truth MSE max frame", q.maxGroundTruthMse);
  }
  if (q.hasTransformError) row("transform error RMS / spacing", std::sqrt(q.transformError) / s);
  std::cout << "most irregular centers (nearest trajectory / spacing):";
  for (int i : mostIrregular(q, 5))
    std::cout << " " << i << " (" << std::setprecision(3) << q.centers[i].nearestTrajectory / s
              << ")";
  std::cout << std::setprecision(6) << "\n\n";
  std::cout << "frame        DFU  outside  cellvol   RMSD/s";
  if (q.hasGroundTruth) std::cout << "  GT RMSE/s";
  std::cout << "\n";
  for (size_t f = 0; f < q.frames.size(); ++f) {
    const FrameQuality& x = q.frames[f];
    std::cout << std::right << std::setw(5) << f << std::fixed << std::setprecision(4)
              << std::setw(11) << x.dfu << std::setw(9) << x.outside << std::setw(9)
              << x.volumeDrift << std::setw(9) << x.kabschRmsd / s;
    if (q.hasGroundTruth) std::cout << std::setw(11) << std::sqrt(x.groundTruthMse) / s;
    std::cout << std::defaultfloat << std::setprecision(6) << "\n";
  }
}

// What one run measured.
struct Measured {
  Sequence sequence;
  SequenceQuality quality;
  InspectMetrics metrics;
  std::optional<TruthReport> truth;
  std::optional<InspectComparison> comparison;
};

Measured measure(const InspectArguments& a, const synth::GroundTruth* skeleton,
                 const Progress& progress, std::vector<std::string>& warnings) {
  const auto part = [&](double from, double to) -> Progress {
    return [=](double f, std::string_view s) { return progress(from + (to - from) * f, s); };
  };
  Measured m{loadSequence(a.sequence, part(0, 0.1), &warnings), {}, {}, {}, {}};
  if (!m.sequence.hasCenters()) throw Error("inspect: '" + m.sequence.name + "' has no centers");
  bool cached = false;
  const SequenceVoxels voxels =
      voxelizeSequenceCached(m.sequence, a.voxelizer, a.voxelCache, part(0.1, 0.6), &cached);
  m.quality = measureQuality(m.sequence, voxels.grids, a.quality, part(0.6, 0.75));
  m.truth = truthReportFor(m.sequence, a.truthCenters, a.truthSurface);
  const std::vector<Points>* given = m.truth ? &m.truth->trajectories : nullptr;
  const std::optional<std::vector<Points>> truth = truthTrajectories(m.sequence, skeleton, given);
  CenterMetricsOptions options;
  options.pcaComponents = a.quality.pcaComponents;
  options.rigidityNeighbours = a.quality.rigidityNeighbours;
  options.truth = truth ? &*truth : nullptr;
  m.metrics = measureInspectMetrics(centersOf(m.sequence), voxels.grids, options, a.metricsCache,
                                    part(0.75, a.compare.empty() ? 1.0 : 0.85));
  if (!m.metrics.cacheNote.empty() && m.metrics.cacheNote != "no cache file")
    warnings.push_back("metrics cache " + a.metricsCache + " not used: " + m.metrics.cacheNote);
  if (!a.compare.empty())
    m.comparison = compareWith(m.sequence, m.metrics, a.compare, voxels.grids, options, skeleton,
                               given, part(0.85, 1.0));
  return m;
}

void run(InspectArguments a) {
  if (a.json && a.csv) throw Error("inspect: choose one of --json and --csv");
  const nlohmann::json trackingJson = readTrackingJson(a);
  const std::string gridSource = voxelizationFromTrackingJson(a, trackingJson);
  std::optional<ConvergenceReport> convergence;
  try {
    convergence = convergenceReport(trackingJson);
  } catch (const Error& e) {
    throw Error("inspect: " + (fs::path(a.sequence) / e.what()).string());
  }
  a.voxelizer.insideTest = enumOption("inspect", "--inside", insideTestNames(), a.inside);
  a.report.metric = enumOption("inspect", "--report-metric", centerMetricNames(), a.reportMetric);
  if (a.thresholdOption->count() > 0) a.report.threshold = a.threshold;
  a.report.out = a.reportOut;
  a.report.review = a.reviewFile;
  const std::optional<synth::GroundTruth> truth = groundTruthFor(a);
  a.quality.truth = truth ? &*truth : nullptr;
  ProgressBar bar("inspect", a.quiet || a.json || a.csv);
  std::vector<std::string> warnings;
  const Measured m = measure(a, truth ? &*truth : nullptr, bar.callback(), warnings);
  bar.finish();
  for (const std::string& warning : warnings)
    std::cerr << "warning: " << warning << "\n";
  if (convergence && !convergence->converged())
    std::cerr << "warning: " << describeConvergence(*convergence)
              << " (tvm track --max-iterations, --max-iterations-first, --convergence)\n";
  const SequenceQuality& q = m.quality;
  const double spacing = q.meanSpacing > 0 ? q.meanSpacing : 1.0;
  nlohmann::json out = toJson(m.sequence, a, gridSource, q, convergence);
  if (m.truth) out["truth"] = toJson(*m.truth, spacing, q.voxelSize);
  out["center_metrics"] = centerMetricsJson(m.metrics.table, m.metrics.frames, m.metrics.summary,
                                            static_cast<size_t>(a.report.worstCount));
  if (m.comparison) out["compare"] = comparisonJson(*m.comparison);
  if (!a.report.out.empty()) {
    writeInspectReport(a.report, m.sequence, a.sequence, out, trackingJson, q, m.metrics,
                       m.comparison ? &*m.comparison : nullptr);
    if (!a.json && !a.csv) std::cerr << "report written to " << a.report.out.string() << "\n";
  }
  if (a.json) {
    std::cout << out.dump(2) << "\n";
  } else if (a.csv) {
    printCsv(q);
  } else {
    printText(m.sequence, a, gridSource, q, convergence);
    if (m.truth) printTruthReport(*m.truth, spacing, q.voxelSize);
    printMetricsText(m.metrics, a.explain);
    if (m.comparison) printComparisonText(m.metrics, *m.comparison, a.explain);
    if (a.explain)
      printOverallExplanations();
    else
      std::cout << "\n(tvm inspect --explain says what each figure means)\n";
  }
}

// The options of the per-center metrics, the comparison, the report and the caches.
void addReportOptions(CLI::App& command, InspectArguments& a) {
  command.add_flag("--explain", a.explain,
                   "Explain every figure of the text report in a line of its own");
  command.add_option("--compare", a.compare,
                     "Another tracking of the same meshes: its metrics side by side with these, "
                     "per frame, overall and per center (when the center counts match)");
  command.add_option("--report", a.reportOut,
                     "Write a self-contained HTML report (plots, tables, thumbnails of the worst "
                     "frames, tracking parameters, review notes) to FILE");
  command
      .add_option(
          "--report-metric", a.reportMetric,
          "Metric of the report's histogram and thumbnails: " + centerMetricNames().expected())
      ->capture_default_str();
  a.thresholdOption = command.add_option(
      "--threshold", a.threshold,
      "The report's threshold for --report-metric, in its units (world units for distances; "
      "default: the 95th percentile of the centers' worst values)");
  command.add_option("--review", a.reviewFile,
                     "The review notes and verdict to report (default: the sequence's "
                     "review.json, when present)");
  command.add_option("--thumbnails", a.report.thumbnails, "Worst frames drawn in the report")
      ->capture_default_str();
  command
      .add_option("--worst", a.report.worstCount,
                  "Worst centers listed per metric (--json and the report)")
      ->capture_default_str();
  command.add_option("--metrics-cache", a.metricsCache,
                     "Cache file of the per-center metrics: read when it was made for these "
                     "centers, voxels and options, else written");
  command.add_option("--voxel-cache", a.voxelCache,
                     "Cache file of the voxel grids: read when it was made for these meshes and "
                     "grid, else written");
}

}  // namespace

void addInspectCommand(CLI::App& app) {
  auto* command = app.add_subcommand(
      "inspect",
      "Report how well a sequence is tracked: DFU, centers outside, PCA compactness, "
      "irregularity, cell-volume drift, Kabsch RMSD, ground-truth errors; overall, per frame "
      "and per center");
  auto a = std::make_shared<InspectArguments>();
  // Without tracking.json, the grid `tvm track` would have used.
  a->voxelizer = TrackingSettings{}.voxelizer;
  command->add_option("sequence", a->sequence, "Tracked sequence folder")->required();
  a->gridOption = command->add_option("--grid", a->voxelizer.resolution,
                                      "Voxels along the longest side (default: tracking.json's, "
                                      "else tvm track's default, " +
                                          std::to_string(a->voxelizer.resolution) + ")");
  a->insideOption = command
                        ->add_option("--inside", a->inside,
                                     "Inside test: " + insideTestNames().expected() +
                                         " (default: tracking.json's)")
                        ->capture_default_str();
  command->add_option("--ground-truth", a->groundTruth,
                      "Generated sample folder with ground_truth/bones.json (default: the "
                      "sequence's own, when present)");
  command->add_option("--truth-centers", a->truthCenters,
                      "Folder of true centers, one file per frame (.xyz or .bin; line i the same "
                      "material in every frame): the drift from them per frame");
  command->add_option("--truth-surface", a->truthSurface,
                      "Folder of surface meshes with one vertex layout (vertex v the same "
                      "material point in every frame): frame 0's centers carried by it are the "
                      "truth");
  command
      ->add_option("--pca-components", a->quality.pcaComponents,
                   "Components kept by the PCA compactness")
      ->capture_default_str();
  command
      ->add_option("--rigidity-neighbours", a->quality.rigidityNeighbours,
                   "Neighbourhood size of the Kabsch RMSD (center included)")
      ->capture_default_str();
  addReportOptions(*command, *a);
  command->add_flag("--json", a->json, "Machine-readable report on stdout");
  command->add_flag("--csv", a->csv, "One CSV table (scope overall/frame/center) on stdout");
  command->add_flag("--quiet", a->quiet, "No progress bar");
  command->callback([a] { run(*a); });
}

}  // namespace tvm::cli
