#include "pipeline/track/convergence_report.h"

#include <algorithm>
#include <limits>
#include <sstream>

#include "pipeline/formats/json_integer.h"
#include "pipeline/model/error.h"

namespace tvm {

ConvergenceReport convergenceReport(const std::vector<FrameStats>& frames,
                                    const TrackingSettings& settings, double voxelSize) {
  ConvergenceReport report;
  report.voxelSize = voxelSize;
  report.threshold = convergenceThreshold(settings, voxelSize);
  report.maxIterations = settings.maxIterations;
  report.maxIterationsFirstStep = settings.maxIterationsFirstStep;
  report.minLastMove = std::numeric_limits<double>::infinity();
  for (size_t f = 1; f < frames.size(); ++f) {
    const FrameStats& s = frames[f];
    if (s.iterations == 0) continue;
    ++report.trackedFrames;
    const int cap = f == 1 ? settings.maxIterationsFirstStep : settings.maxIterations;
    // The tracker stops as soon as a move falls below the threshold, so a frame that did so
    // on its last allowed iteration converged.
    if (s.iterations < cap || s.lastMove < report.threshold) continue;
    const int frame = static_cast<int>(f);
    if (!report.capped.empty() && report.capped.back().last == frame - 1)
      report.capped.back().last = frame;
    else
      report.capped.push_back({frame, frame});
    ++report.cappedCount;
    report.minLastMove = std::min(report.minLastMove, s.lastMove);
    report.maxLastMove = std::max(report.maxLastMove, s.lastMove);
  }
  if (report.cappedCount == 0) report.minLastMove = 0;
  return report;
}

std::optional<ConvergenceReport> convergenceReport(const nlohmann::json& trackingJson) {
  if (!trackingJson.is_object() || !trackingJson.contains("settings") ||
      !trackingJson.contains("voxel_size") || !trackingJson.contains("frames"))
    return std::nullopt;
  try {
    const TrackingSettings settings = trackingSettingsFromJson(trackingJson.at("settings"));
    std::vector<FrameStats> stats;
    for (const nlohmann::json& frame : trackingJson.at("frames")) {
      FrameStats s;
      s.iterations = jsonIntegerOr<int>(frame, "iterations", 0);
      s.lastMove = frame.value("last_move", 0.0);
      stats.push_back(s);
    }
    return convergenceReport(stats, settings, trackingJson.at("voxel_size").get<double>());
  } catch (const nlohmann::json::exception& e) {
    throw Error(std::string("tracking.json: expected settings, voxel_size and per-frame "
                            "iterations and last_move (") +
                e.what() + ")");
  } catch (const Error& e) {  // an unknown name among the settings
    throw Error(std::string("tracking.json: ") + e.what());
  }
}

std::string formatFrameRanges(const std::vector<FrameRange>& ranges) {
  std::string out;
  for (const FrameRange& r : ranges) {
    if (!out.empty()) out += ", ";
    out += std::to_string(r.first);
    if (r.last != r.first) out += "–" + std::to_string(r.last);
  }
  return out;
}

std::string describeConvergence(const ConvergenceReport& r) {
  if (r.converged()) return {};
  const double voxel = r.voxelSize > 0 ? r.voxelSize : 1.0;
  const bool firstCapped = r.capped.front().first == 1;
  const bool otherCapped = r.cappedCount > (firstCapped ? 1 : 0);
  std::ostringstream text;
  text.precision(3);
  text << "tracking stopped at the iteration cap before converging in " << r.cappedCount << " of "
       << r.trackedFrames << " tracked frame" << (r.trackedFrames == 1 ? "" : "s") << " ("
       << formatFrameRanges(r.capped) << "): the last iteration still moved a center by "
       << r.minLastMove / voxel;
  if (r.maxLastMove > r.minLastMove) text << "–" << r.maxLastMove / voxel;
  text << " voxel, the threshold is " << r.threshold / voxel
       << " voxel, so those frames' centers may lag the motion; raise the cap (now ";
  if (otherCapped) text << r.maxIterations << " per frame";
  if (otherCapped && firstCapped) text << ", ";
  if (firstCapped) text << r.maxIterationsFirstStep << " for frame 1";
  text << ") or loosen the convergence threshold";
  return text.str();
}

nlohmann::json toJson(const ConvergenceReport& r) {
  nlohmann::json ranges = nlohmann::json::array();
  for (const FrameRange& range : r.capped)
    ranges.push_back({range.first, range.last});
  const double voxel = r.voxelSize > 0 ? r.voxelSize : 1.0;
  return {{"converged", r.converged()},
          {"tracked_frames", r.trackedFrames},
          {"capped_frames", r.cappedCount},
          {"capped_ranges", ranges},
          {"threshold_voxels", r.threshold / voxel},
          {"last_move_voxels", {{"min", r.minLastMove / voxel}, {"max", r.maxLastMove / voxel}}},
          {"max_iterations", r.maxIterations},
          {"max_iterations_first_step", r.maxIterationsFirstStep}};
}

}  // namespace tvm
