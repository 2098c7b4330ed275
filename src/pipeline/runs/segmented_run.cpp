#include "pipeline/runs/segmented_run.h"

#include <chrono>
#include <ctime>
#include <fstream>

#include "pipeline/formats/atomic_file.h"
#include "pipeline/formats/sequence_loader.h"
#include "pipeline/formats/sequence_writer.h"
#include "pipeline/model/error.h"
#include "pipeline/runs/tracking_report.h"
#include "pipeline/runs/tracking_run.h"
#include "pipeline/track/voxelizer.h"

namespace tvm {
namespace fs = std::filesystem;
namespace {

nlohmann::json readReport(const fs::path& folder) {
  const fs::path file = folder / "tracking.json";
  std::ifstream in(file);
  if (!in) return nullptr;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw Error(file.string() + ": malformed tracking report (" + e.what() + ")");
  }
}

Sequence framesOf(const Sequence& sequence, SegmentRange range) {
  Sequence part;
  part.name = sequence.name;
  part.fps = sequence.fps;
  part.layout = sequence.layout;
  part.frames.assign(sequence.frames.begin() + long(range.first),
                     sequence.frames.begin() + long(range.end));
  return part;
}

void checkPlan(const Sequence& sequence, const std::vector<SegmentRange>& plan, size_t k) {
  if (k >= plan.size() || plan.back().end != sequence.frames.size())
    throw Error("track: segment " + std::to_string(k) + " is not one of the " +
                std::to_string(plan.size()) + " segments of this " +
                std::to_string(sequence.frames.size()) + "-frame sequence");
}

// The segment's process CPU time is added to its tracking.json, over all its runs.
void addCpuSeconds(const fs::path& folder, double seconds) {
  nlohmann::json report = readReport(folder);
  report["cpu_seconds"] = report.value("cpu_seconds", 0.0) + seconds;
  writeFileAtomically(folder / "tracking.json", report.dump(2) + "\n");
}

}  // namespace

fs::path segmentsFolder(const fs::path& out) {
  const fs::path clean = out.lexically_normal();
  const fs::path name = clean.has_filename() ? clean.filename() : clean.parent_path().filename();
  const fs::path parent =
      clean.has_filename() ? clean.parent_path() : clean.parent_path().parent_path();
  return parent / (name.string() + ".segments");
}

fs::path segmentFolder(const fs::path& out, size_t k) {
  return segmentsFolder(out) / ("segment_" + std::to_string(k));
}

SegmentState segmentState(const fs::path& out, size_t k) {
  const nlohmann::json report = readReport(segmentFolder(out, k));
  if (report.is_null()) return SegmentState::Missing;
  return report.value("complete", false) ? SegmentState::Complete : SegmentState::Interrupted;
}

size_t segmentFramesDone(const fs::path& out, size_t k) {
  try {
    const nlohmann::json report = readReport(segmentFolder(out, k));
    return report.is_object() ? report.value("frames_done", size_t{0}) : 0;
  } catch (const Error&) {
    return 0;  // being written: a progress reader asks again
  }
}

void trackSegment(const Sequence& sequence, const TrackingSettings& settings, CentersFormat format,
                  const std::vector<SegmentRange>& plan, size_t k, const fs::path& out,
                  const fs::path& input, const Progress& progress) {
  checkPlan(sequence, plan, k);
  const fs::path folder = segmentFolder(out, k);
  const SegmentState state = segmentState(out, k);
  if (state == SegmentState::Complete) return;
  const std::clock_t start = std::clock();
  const Sequence part = framesOf(sequence, plan[k]);
  if (state == SegmentState::Interrupted) {
    resumeTrackingRun(part, folder, progress);
  } else {
    // Every segment on the whole sequence's voxel size, so their cells are comparable.
    TrackingSettings own = settings;
    if (own.voxelizer.sequenceVoxelSize)
      own.voxelizer.sharedVoxelSize =
          FrameVoxelizer(sequence, settings.voxelizer).sharedVoxelSize();
    fs::create_directories(segmentsFolder(out));
    startTrackingRun(part, own, format, folder, input, progress);
  }
  addCpuSeconds(folder, double(std::clock() - start) / CLOCKS_PER_SEC);
}

nlohmann::json seamFiguresJson(const SeamFigures& s, double voxelSize) {
  const double v = voxelSize > 0 ? voxelSize : 1.0;
  return {{"overlap", {s.overlapFirst, s.overlapEnd}},
          {"window", {s.windowFirst, s.windowEnd}},
          {"match_rms_voxels", s.matchRms / v},
          {"normal_step_p95_voxels", s.normalP95 / v},
          {"normal_step_max_voxels", s.normalMax / v},
          {"switch_jump_max_voxels", s.switchJumpMax / v},
          {"switch_jump_p95_voxels", s.switchJumpP95 / v},
          {"seam_jump_max_voxels", s.jumpMax / v},
          {"seam_jump_p95_voxels", s.jumpP95 / v},
          {"seam_step_max_voxels", s.stepMax / v},
          {"worst_jump_over_own_p95", s.worstRatio},
          {"centers_above_own_p95", s.centersAboveOwnP95},
          {"window_median", s.windowMedian},
          {"window_max", s.windowMax}};
}

namespace {

struct SegmentRun {
  SegmentTracking tracking;
  nlohmann::json report;
};

SegmentRun readSegmentRun(const fs::path& out, const std::vector<SegmentRange>& plan, size_t k) {
  const fs::path folder = segmentFolder(out, k);
  if (segmentState(out, k) != SegmentState::Complete)
    throw Error(folder.string() + ": segment " + std::to_string(k) + " (frames " +
                std::to_string(plan[k].first) + "–" + std::to_string(plan[k].end - 1) +
                ") is not tracked to the end yet; track it first (tvm track … --segment " +
                std::to_string(k) + ")");
  SegmentRun run;
  run.report = readReport(folder);
  const Sequence tracked = loadSequence(folder);
  if (tracked.frames.size() != plan[k].size())
    throw Error(folder.string() + ": holds " + std::to_string(tracked.frames.size()) +
                " frames, segment " + std::to_string(k) + " has " + std::to_string(plan[k].size()));
  run.tracking.range = plan[k];
  for (const Frame& frame : tracked.frames) {
    run.tracking.centers.push_back(*frame.centers);
    run.tracking.transforms.push_back(*frame.centerTransforms);
  }
  return run;
}

// tracking.json of the stitched run: the segments' frame records where each is the one kept,
// their stage times summed, the plan and the seams.
nlohmann::json stitchedReport(const Sequence& sequence, const TrackingSettings& settings,
                              CentersFormat format, const fs::path& input,
                              const std::vector<SegmentRun>& runs, const StitchedRun& result,
                              double wallSeconds) {
  nlohmann::json report = newTrackingReport(sequence, settings, format, input);
  StageSeconds seconds;
  nlohmann::json segments = nlohmann::json::array();
  for (size_t k = 0; k < runs.size(); ++k) {
    const SegmentRange r = runs[k].tracking.range;
    const size_t until = k + 1 < runs.size() ? runs[k + 1].tracking.range.first : r.end;
    for (size_t f = r.first; f < until; ++f)
      report["frames"].push_back(runs[k].report.at("frames").at(f - r.first));
    seconds += recordedStageSeconds(runs[k].report);
    segments.push_back({{"first", r.first},
                        {"end", r.end},
                        {"cpu_seconds", result.segmentCpuSeconds[k]},
                        {"wall_seconds", recordedWallSeconds(runs[k].report)}});
  }
  report["frames_done"] = sequence.frames.size();
  TrackingResult figures;
  figures.voxelSize = runs.front().report.value("voxel_size", 0.0);
  figures.meanSpacing = runs.front().report.value("mean_center_spacing", 0.0);
  figures.affinityPairs = runs.front().report.value("affinity_pairs", std::int64_t{0});
  setTrackingFigures(report, figures, seconds, wallSeconds);
  nlohmann::json seams = nlohmann::json::array();
  for (const SeamFigures& s : result.stitched.seams)
    seams.push_back(seamFiguresJson(s, figures.voxelSize));
  report["segments"] = {{"count", runs.size()}, {"ranges", segments}, {"seams", seams}};
  setTrackingQuality(report, result.quality);
  return report;
}

}  // namespace

StitchedRun stitchSegmentRuns(const Sequence& sequence, const TrackingSettings& settings,
                              CentersFormat format, const std::vector<SegmentRange>& plan,
                              const fs::path& out, const fs::path& input,
                              const Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  checkPlan(sequence, plan, 0);
  if (fs::exists(out)) throw Error("track: output folder '" + out.string() + "' already exists");
  std::vector<SegmentRun> runs;
  std::vector<SegmentTracking> segments;
  StitchedRun result;
  for (size_t k = 0; k < plan.size(); ++k) {
    runs.push_back(readSegmentRun(out, plan, k));
    segments.push_back(runs.back().tracking);
    result.segmentCpuSeconds.push_back(runs.back().report.value("cpu_seconds", 0.0));
  }
  report(progress, 0.1, "stitching");
  result.stitched = stitchSegments(segments);
  Sequence tracked = sequence;
  tracked.centersFormat = format == CentersFormat::Xyz ? CentersFormat::Xyz : CentersFormat::Bin;
  for (size_t f = 0; f < tracked.frames.size(); ++f) {
    Frame& frame = tracked.frames[f];
    frame.centers = result.stitched.centers[f];
    frame.centerTransforms = result.stitched.transforms[f];
    frame.centersFileName.clear();
    frame.transformsFileName.clear();
  }
  const auto stage = [&](double from, double to) -> Progress {
    return [=](double f, std::string_view s) {
      return !progress || progress(from + (to - from) * f, s);
    };
  };
  result.quality = measureQuality(tracked, settings.voxelizer, {}, stage(0.2, 0.9));
  result.folder = saveSequence(tracked, out, input, stage(0.9, 1.0), [&](const fs::path& folder) {
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const nlohmann::json r =
        stitchedReport(tracked, settings, tracked.centersFormat, input, runs, result, wall);
    writeFileAtomically(folder / "tracking.json", r.dump(2) + "\n");
  });
  std::error_code ec;
  fs::remove_all(segmentsFolder(out), ec);
  return result;
}

}  // namespace tvm
