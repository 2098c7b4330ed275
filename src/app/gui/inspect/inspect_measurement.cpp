#include "app/gui/inspect/inspect_measurement.h"

#include <fstream>

#include "pipeline/model/error.h"
#include "pipeline/quality/center_metrics_file.h"
#include "pipeline/synth/ground_truth.h"
#include "pipeline/synth/ground_truth_file.h"
#include "pipeline/track/tracking_settings.h"
#include "pipeline/track/voxel_grids_file.h"

namespace tvm {

namespace fs = std::filesystem;

nlohmann::json readTrackingJson(const fs::path& folder) {
  std::ifstream in(folder / "tracking.json");
  if (!in) return nullptr;
  nlohmann::json json = nlohmann::json::parse(in, nullptr, false);
  return json.is_discarded() ? nlohmann::json(nullptr) : json;
}

VoxelizerOptions voxelizationOf(const nlohmann::json& tracking, std::string* from) {
  VoxelizerOptions options = TrackingSettings{}.voxelizer;
  if (from) *from = "default";
  if (!tracking.is_object()) return options;
  try {
    const auto& v = tracking.at("settings").at("voxelization");
    options.resolution = v.at("grid").get<int>();
    options.insideTest = insideTestFromString(v.at("inside_test").get<std::string>());
    options.sequenceVoxelSize = v.at("sequence_voxel_size").get<bool>();
    options.beta = v.at("winding_beta").get<double>();
    if (from) *from = "tracking.json";
  } catch (const std::exception&) {
    return TrackingSettings{}.voxelizer;  // an older or foreign tracking.json: the defaults
  }
  return options;
}

namespace {

// Where a generated sample's skeleton carries frame 0's centers, as `tvm inspect` does.
std::optional<std::vector<Points>> truthOf(const Sequence& sequence, const fs::path& folder) {
  if (!fs::exists(folder / "ground_truth" / "bones.json")) return std::nullopt;
  const synth::GroundTruth skeleton = synth::readGroundTruth(folder);
  std::vector<Points> truth;
  const Points& first = *sequence.frames.front().centers;
  for (int f = 0; f < sequence.frameCount(); ++f)
    truth.push_back(synth::mapPoints(skeleton, 0, f, first));
  return truth;
}

}  // namespace

InspectMeasurement measureForInspect(const Sequence& sequence, const fs::path& folder,
                                     const InspectCaches& caches, const Progress& progress) {
  if (!sequence.hasCenters()) throw Error("inspect: '" + sequence.name + "' has no centers");
  const auto part = [&](double from, double to) -> Progress {
    return [=](double f, std::string_view s) {
      return !progress || progress(from + (to - from) * f, s);
    };
  };
  InspectMeasurement m;
  m.tracking = readTrackingJson(folder);
  m.voxelizer = voxelizationOf(m.tracking, &m.gridFrom);
  m.voxels = voxelizeSequenceCached(sequence, m.voxelizer, caches.voxels, part(0, 0.7),
                                    &m.voxelsFromCache);
  std::vector<Points> centers;
  for (const Frame& f : sequence.frames)
    centers.push_back(*f.centers);
  std::optional<std::vector<Points>> truth;
  try {
    truth = truthOf(sequence, folder);
  } catch (const Error&) {
    truth.reset();  // a damaged ground truth: the other metrics still help
  }
  CenterMetricsOptions options;
  options.truth = truth ? &*truth : nullptr;
  const uint64_t key = centerMetricsKey(centers, voxelGridsKey(m.voxels.grids), options);
  if (!caches.metrics.empty()) {
    CachedCenterMetrics cached = readCenterMetricsFile(caches.metrics, key);
    if (cached.table) {
      m.table = std::move(*cached.table);
      m.metricsFromCache = true;
    }
  }
  if (!m.metricsFromCache) {
    m.table = measureCenterMetrics(centers, m.voxels.grids, options, part(0.7, 1.0));
    if (!caches.metrics.empty()) writeCenterMetricsFile(caches.metrics, key, m.table);
  }
  m.frames = summarizeFrames(m.table);
  m.summary = summarizeSequence(m.table, m.frames);
  report(progress, 1.0, "measured");
  return m;
}

}  // namespace tvm
