#include "pipeline/runs/tracking_report.h"

#include <algorithm>
#include <iterator>

namespace tvm {
namespace {

constexpr const char* kStages[] = {"voxelize", "sample", "assign", "kabsch", "affinity"};

nlohmann::json frameRecord(const TrackingResult& r, size_t f) {
  const FrameStats& s = r.frames[f];
  return {{"iterations", s.iterations},
          {"last_move", s.lastMove},
          {"uniformity_energy", s.uniformityEnergy},
          {"smoothness_energy", s.smoothnessEnergy},
          {"voxels", s.voxels},
          {"inside_test", toString(r.insideTest[f])}};
}

}  // namespace

nlohmann::json frameVertexCounts(const Sequence& sequence) {
  nlohmann::json counts = nlohmann::json::array();
  for (const Frame& frame : sequence.frames)
    counts.push_back(frame.vertices.rows());
  return counts;
}

nlohmann::json newTrackingReport(const Sequence& sequence, const TrackingSettings& settings,
                                 CentersFormat format, const std::filesystem::path& input) {
  return {
      {"complete", false},
      {"frames_done", 0},
      {"frame_count", sequence.frames.size()},
      {"frame_vertices", frameVertexCounts(sequence)},
      {"input", std::filesystem::absolute(input).lexically_normal().string()},
      {"centers_format",
       centersFormatNames().name(format == CentersFormat::Xyz ? CentersFormat::Xyz
                                                              : CentersFormat::Bin)},
      {"settings", toJson(settings)},
      {"seed", settings.sampling.seed},
      {"first_centers_given", false},  // true: frame 0's centers were handed in, not sampled
      {"seconds", nlohmann::json::object()},
      {"frames", nlohmann::json::array()},
  };
}

void setTrackedFrame(nlohmann::json& report, const TrackingResult& result, size_t f) {
  auto& frames = report["frames"];
  while (frames.size() > f)
    frames.erase(frames.size() - 1);
  frames.push_back(frameRecord(result, f));
  report["frames_done"] = f + 1;
}

void setTrackingFigures(nlohmann::json& report, const TrackingResult& result,
                        const StageSeconds& seconds, double wallSeconds) {
  report["voxel_size"] = result.voxelSize;
  report["mean_center_spacing"] = result.meanSpacing;
  report["affinity_pairs"] = result.affinityPairs;
  const double frames = std::max<double>(1.0, static_cast<double>(report["frames"].size()));
  report["seconds"] = {{"wall", wallSeconds},
                       {"voxelize", seconds.voxelize},
                       {"sample", seconds.sample},
                       {"assign", seconds.assign},
                       {"kabsch", seconds.kabsch},
                       {"affinity", seconds.affinity},
                       {"per_frame", seconds.total() / frames}};
}

void setTrackingQuality(nlohmann::json& report, const SequenceQuality& quality) {
  auto& frames = report["frames"];
  for (size_t f = 0; f < frames.size() && f < quality.frames.size(); ++f) {
    frames[f]["dfu"] = quality.frames[f].dfu;
    frames[f]["centers_outside"] = quality.frames[f].outside;
  }
  report["metrics"] = {{"dfu_mean", quality.meanDfu},
                       {"dfu_max", quality.maxDfu},
                       {"centers_outside_max", quality.maxOutside},
                       {"centers_outside_total", quality.totalOutside}};
  report["complete"] = true;
}

StageSeconds recordedStageSeconds(const nlohmann::json& report) {
  StageSeconds s;
  const nlohmann::json recorded = report.value("seconds", nlohmann::json::object());
  double* fields[] = {&s.voxelize, &s.sample, &s.assign, &s.kabsch, &s.affinity};
  for (size_t k = 0; k < std::size(kStages); ++k)
    *fields[k] = recorded.value(kStages[k], 0.0);
  return s;
}

double recordedWallSeconds(const nlohmann::json& report) {
  return report.value("seconds", nlohmann::json::object()).value("wall", 0.0);
}

}  // namespace tvm
