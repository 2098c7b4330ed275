#include "pipeline/runs/tracking_run.h"

#include <chrono>
#include <cstdio>
#include <fstream>

#include "pipeline/formats/atomic_file.h"
#include "pipeline/formats/centers_file.h"
#include "pipeline/formats/hidden_temporaries.h"
#include "pipeline/formats/json_integer.h"
#include "pipeline/formats/parallel_frames.h"
#include "pipeline/formats/sequence_writer.h"
#include "pipeline/formats/tracker_transforms.h"
#include "pipeline/model/error.h"
#include "pipeline/runs/tracked_copy.h"
#include "pipeline/runs/tracking_report.h"
#include "pipeline/track/tracking_checkpoint_file.h"

namespace tvm {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;
constexpr const char* kReport = "tracking.json";
constexpr const char* kState = "tracking_state.bin";

// The names saveSequence gives a frame's files when they have none (sequence_writer.cpp).
std::string padded(size_t f) {
  char text[24];
  std::snprintf(text, sizeof text, "%04zu", f);
  return text;
}
std::string centersName(size_t f, CentersFormat format) {
  return "mesh_" + padded(f) + (format == CentersFormat::Xyz ? ".xyz" : ".bin");
}
std::string transformsName(size_t f, int K) {
  return "transform_" + std::to_string(K) + "_" + padded(f) + ".txt";
}

// The state of one run while it goes: the report as written so far, and the grids it saw.
class RunWriter {
 public:
  RunWriter(const Sequence& sequence, fs::path folder, nlohmann::json report, CentersFormat format,
            int K)
      : sequence_(sequence),
        folder_(std::move(folder)),
        report_(std::move(report)),
        format_(format),
        K_(K),
        grids_(sequence.frames.size()),
        before_(recordedStageSeconds(report_)),
        wallBefore_(recordedWallSeconds(report_)),
        start_(Clock::now()) {}

  void frameFinished(size_t f, const VoxelGrid& grid, const TrackingResult& r,
                     const TrackingCheckpoint& checkpoint) {
    const fs::path centers = folder_ / "centers";
    writeFileAtomically(centers / centersName(f, format_), format_ == CentersFormat::Xyz
                                                               ? formatCentersXyz(r.centers[f])
                                                               : formatCentersBin(r.centers[f]));
    writeFileAtomically(centers / transformsName(f, K_), formatTrackerTransforms(r.transforms[f]));
    grids_[f] = grid;
    setTrackedFrame(report_, r, f);
    setFigures(r);
    writeReport();
    writeTrackingCheckpoint(folder_ / kState, checkpoint);
  }

  // Completes a run killed after its last frame and its state's removal, before the final
  // report: every frame's files are there; the figures the tracker would give are the ones
  // the report recorded after the last frame.
  TrackingRun finishWritten(const TrackingSettings& settings, const Progress& progress) {
    const size_t n = sequence_.frames.size();
    TrackingResult result;
    result.centers.resize(n);
    result.transforms.resize(n);
    result.frames.resize(n);
    result.insideTest.resize(n);
    result.meanSpacing = report_.value("mean_center_spacing", 0.0);
    result.affinityPairs = report_.value("affinity_pairs", std::int64_t{0});
    return finish(std::move(result), n, settings, progress);
  }

  // This run's stage times added to those of the run it continues.
  void setFigures(const TrackingResult& r) {
    StageSeconds total = before_;
    total += r.seconds;
    setTrackingFigures(report_, r, total,
                       wallBefore_ + std::chrono::duration<double>(Clock::now() - start_).count());
  }

  void writeReport() { writeFileAtomically(folder_ / kReport, report_.dump(2) + "\n"); }

  // Completes the folder: the frames finished before this run read back, the quality measured
  // on every frame's grid, the report marked complete and the state removed.
  TrackingRun finish(TrackingResult result, size_t resumedAt, const TrackingSettings& settings,
                     const Progress& progress) {
    const size_t n = sequence_.frames.size();
    const fs::path centers = folder_ / "centers";
    for (size_t f = 0; f < resumedAt; ++f) {
      result.centers[f] = readCenters(centers / centersName(f, format_));
      result.transforms[f] = readTrackerTransforms(centers / transformsName(f, K_));
    }
    const FrameVoxelizer voxelizer(sequence_, settings.voxelizer);
    forEachFrameInParallel(
        resumedAt, [&](size_t f) { grids_[f] = voxelizer.voxelize(f); }, progress, "measuring");
    Sequence tracked;
    tracked.frames.resize(n);
    for (size_t f = 0; f < n; ++f) {
      tracked.frames[f].vertices = sequence_.frames[f].vertices;
      tracked.frames[f].triangles = sequence_.frames[f].triangles;
      tracked.frames[f].centers = result.centers[f];
      tracked.frames[f].centerTransforms = result.transforms[f];
    }
    TrackingRun run;
    run.quality = measureQuality(tracked, grids_);
    // Frame 0's voxel size, as the start of a run records it: a resumed run tracked no frame
    // 0 (and after the last frame's state, no frame at all), and with per-frame voxel sizes
    // its own first frame's would be another.
    result.voxelSize = grids_[0].spec().voxelSize;
    setFigures(result);
    setTrackingQuality(report_, run.quality);
    // The state goes before the report says complete: killed between the two, the folder is
    // an incomplete run with every frame written, which --resume completes (finishWritten);
    // the other order could leave a complete run with a stale state in it.
    std::error_code ec;
    fs::remove(folder_ / kState, ec);
    writeReport();
    run.folder = folder_;
    run.result = std::move(result);
    run.resumedAt = resumedAt;
    run.seconds = std::chrono::duration<double>(Clock::now() - start_).count();
    return run;
  }

 private:
  const Sequence& sequence_;
  fs::path folder_;
  nlohmann::json report_;
  CentersFormat format_;
  int K_;
  std::vector<VoxelGrid> grids_;
  StageSeconds before_;  // of the runs before this one in the folder
  double wallBefore_;
  Clock::time_point start_;
};

TrackingRun run(const Sequence& sequence, const TrackingSettings& settings, RunWriter& writer,
                const TrackingCheckpoint* resume, const Progress& progress,
                const Points* firstCenters = nullptr) {
  const FrameVoxelizer voxelizer(sequence, settings.voxelizer);
  TrackingHooks hooks;
  hooks.resume = resume;
  hooks.firstCenters = firstCenters;
  hooks.frameFinished = [&](size_t f, const VoxelGrid& grid, const TrackingResult& r,
                            const TrackingCheckpoint& c) { writer.frameFinished(f, grid, r, c); };
  const auto stage = [&](double from, double to) -> Progress {
    if (!progress) return {};
    return [=](double f, std::string_view s) { return progress(from + (to - from) * f, s); };
  };
  TrackingResult result = trackFrames(voxelizer, settings, stage(0.0, 0.95), hooks);
  return writer.finish(std::move(result), resume ? resume->framesDone : 0, settings,
                       stage(0.95, 1.0));
}

}  // namespace

TrackingRun startTrackingRun(const Sequence& sequence, const TrackingSettings& settings,
                             CentersFormat format, const fs::path& target, const fs::path& input,
                             const Progress& progress, const Points* firstCenters) {
  if (sequence.frames.empty()) throw Error("track: the sequence has no frames");
  format = format == CentersFormat::Xyz ? CentersFormat::Xyz : CentersFormat::Bin;
  // The meshes first, as a new folder (atomically, never over the input).
  Sequence meshes;
  meshes.name = sequence.name;
  meshes.fps = sequence.fps;
  meshes.layout = sequence.layout;
  meshes.frames.resize(sequence.frames.size());
  for (size_t f = 0; f < sequence.frames.size(); ++f) {
    meshes.frames[f].vertices = sequence.frames[f].vertices;
    meshes.frames[f].triangles = sequence.frames[f].triangles;
    meshes.frames[f].meshFileName = sequence.frames[f].meshFileName;
    meshes.frames[f].surface = sequence.frames[f].surface;  // a tracked copy stays textured
  }
  nlohmann::json report = newTrackingReport(sequence, settings, format, input);
  report["first_centers_given"] = firstCenters != nullptr;  // the report's default: false
  // The report goes in with the meshes, before the rename: the folder never shows under its
  // name without one (it would be neither a run to resume nor a new output folder).
  const fs::path folder = saveSequence(meshes, target, input, {}, [&](const fs::path& temporary) {
    fs::create_directories(temporary / "centers");
    writeFileAtomically(temporary / kReport, report.dump(2) + "\n");
  });
  RunWriter writer(sequence, folder, std::move(report), format, settings.sampling.centers);
  try {
    return run(sequence, settings, writer, nullptr, progress, firstCenters);
  } catch (const Cancelled&) {
    // Without a finished frame there is no state to resume from: the folder goes.
    std::error_code ec;
    if (!fs::exists(folder / kState, ec)) fs::remove_all(folder, ec);
    throw;
  }
}

namespace {

TrackingRun fromCopy(TrackedCopy copy) {
  TrackingRun run;
  run.folder = std::move(copy.folder);
  run.result = std::move(copy.result);
  run.quality = std::move(copy.quality);
  run.seconds = copy.seconds;
  return run;
}

void checkFirstCenters(const TrackingSettings& settings, const Points* firstCenters) {
  if (settings.refinement && firstCenters)
    throw Error("track: given first centers cannot be refined (refinement resamples them)");
}

}  // namespace

TrackingRun trackIntoNewFolder(const Sequence& sequence, const TrackingSettings& settings,
                               CentersFormat format, const fs::path& target, const fs::path& input,
                               const Progress& progress, const Points* firstCenters) {
  checkFirstCenters(settings, firstCenters);
  if (settings.refinement)
    return fromCopy(writeTrackedCopy(sequence, settings, format, target, input, progress));
  return startTrackingRun(sequence, settings, format, target, input, progress, firstCenters);
}

TrackingRun trackIntoNewFolder(Sequence&& sequence, const TrackingSettings& settings,
                               CentersFormat format, const fs::path& target, const fs::path& input,
                               const Progress& progress, const Points* firstCenters) {
  checkFirstCenters(settings, firstCenters);
  if (settings.refinement)
    return fromCopy(
        writeTrackedCopy(std::move(sequence), settings, format, target, input, progress));
  return startTrackingRun(sequence, settings, format, target, input, progress, firstCenters);
}

InterruptedRun readInterruptedRun(const fs::path& folder) {
  const fs::path file = folder / kReport;
  std::ifstream in(file);
  if (!in)
    throw Error(file.string() + ": not found (expected the output folder of a `tvm track` run)");
  InterruptedRun r;
  try {
    r.report = nlohmann::json::parse(in);
    if (r.report.value("complete", true))
      throw Error(folder.string() + ": the run there is complete (nothing to resume)");
    try {
      r.settings = trackingSettingsFromJson(r.report.at("settings"));
      r.format = centersFormatNames().parse(r.report.at("centers_format").get<std::string>());
    } catch (const Error& e) {  // an unknown name
      throw Error(file.string() + ": " + e.what());
    }
    r.framesDone = jsonInteger<size_t>(r.report.at("frames_done"), "frames_done");
    r.frameCount = jsonInteger<size_t>(r.report.at("frame_count"), "frame_count");
  } catch (const nlohmann::json::exception& e) {
    throw Error(file.string() + ": malformed tracking report (" + e.what() + ")");
  }
  return r;
}

TrackingRun resumeTrackingRun(const Sequence& sequence, const fs::path& folder,
                              const Progress& progress) {
  const InterruptedRun interrupted = readInterruptedRun(folder);
  if (interrupted.frameCount != sequence.frames.size() ||
      interrupted.report.at("frame_vertices") != frameVertexCounts(sequence))
    throw Error(folder.string() + ": was tracked from another sequence (" +
                std::to_string(interrupted.frameCount) + " frames, from " +
                interrupted.report.value("input", std::string("?")) + "), not this one with " +
                std::to_string(sequence.frames.size()) + " frames");
  // Temporaries of the writes the interrupted run was killed in (their writer is gone).
  removeStaleTemporaries(folder);
  removeStaleTemporaries(folder / "centers");
  RunWriter writer(sequence, folder, interrupted.report, interrupted.format,
                   interrupted.settings.sampling.centers);
  std::error_code ec;
  if (!fs::exists(folder / kState, ec) && interrupted.framesDone == interrupted.frameCount &&
      interrupted.frameCount > 0)
    return writer.finishWritten(interrupted.settings, progress);
  if (!fs::exists(folder / kState, ec)) {
    // Stopped before the first frame's state was written (the report may already count that
    // frame: it is written first): the run starts over, with its own parameters, and gives
    // the same files. Given first centers are not kept in the folder, so that run cannot.
    if (interrupted.report.value("first_centers_given", false))
      throw Error(folder.string() + ": the run stopped before its first frame was finished and " +
                  "its frame-0 centers were given (--first-centers), which the folder does not " +
                  "keep; start a new run with them");
    return run(sequence, interrupted.settings, writer, nullptr, progress);
  }
  const TrackingCheckpoint checkpoint = readTrackingCheckpoint(folder / kState);
  if (checkpoint.framesDone > interrupted.framesDone)
    throw Error((folder / kState).string() + ": is ahead of " + kReport + " (" +
                std::to_string(checkpoint.framesDone) + " frames against " +
                std::to_string(interrupted.framesDone) + ")");
  return run(sequence, interrupted.settings, writer, &checkpoint, progress);
}

}  // namespace tvm
