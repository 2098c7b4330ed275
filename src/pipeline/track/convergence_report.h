#pragma once
// Which tracked frames stopped at their iteration cap before meeting the convergence
// threshold, so `tvm track`, `tvm inspect` and the workstation can say so. A frame f ≥ 1
// stops when no center moved by the threshold (convergenceThreshold, frame_tracker.h) in its
// last iteration,
// or after `maxIterations` (`maxIterationsFirstStep` for frame 1); the second case leaves
// its centers short of the energy minimum. Frame 0 is Lloyd sampling with its own stop
// rule and is not judged here.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/track/frame_tracker.h"
#include "pipeline/track/tracking_settings.h"

namespace tvm {

struct FrameRange {
  int first = 0;
  int last = 0;  // inclusive
};

struct ConvergenceReport {
  int trackedFrames = 0;           // frames judged (1 … F − 1 that have stats)
  std::vector<FrameRange> capped;  // frames that stopped at their cap, as maximal runs
  int cappedCount = 0;
  double threshold = 0;    // world units
  double voxelSize = 0;    // world units
  double minLastMove = 0;  // over the capped frames, world units
  double maxLastMove = 0;
  int maxIterations = 0;
  int maxIterationsFirstStep = 0;

  bool converged() const { return cappedCount == 0; }
};

// `frames[f]` are frame f's stats (frame 0 ignored; a frame with 0 iterations has no stats,
// e.g. before a resume, and is skipped). `voxelSize` is the run's voxel size (with
// --per-frame-voxel-size each frame stopped on its own, so a frame that met its threshold on
// its very last iteration may then be judged by a slightly different one).
ConvergenceReport convergenceReport(const std::vector<FrameStats>& frames,
                                    const TrackingSettings& settings, double voxelSize);

// The same from a tracking.json (tracking_report.h): its settings, voxel_size and per-frame
// iterations and last_move. nullopt when the report lacks them (no frame tracked yet);
// throws Error when they are there but malformed.
std::optional<ConvergenceReport> convergenceReport(const nlohmann::json& trackingJson);

// "1, 5–7, 12": the ranges as a person reads them.
std::string formatFrameRanges(const std::vector<FrameRange>& ranges);

// One paragraph for a person: how many frames, which, their last move against the threshold
// in voxels, and what to do. Empty when every frame converged.
std::string describeConvergence(const ConvergenceReport& report);

// The machine-readable form (`tvm inspect --json`): frames as [first, last] pairs, moves in
// voxels.
nlohmann::json toJson(const ConvergenceReport& report);

}  // namespace tvm
