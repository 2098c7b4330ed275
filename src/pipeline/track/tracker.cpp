#include "pipeline/track/tracker.h"

#include <chrono>
#include <string>

#include "pipeline/model/error.h"
#include "pipeline/track/lloyd_sampling.h"

namespace tvm {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

struct GridSource {
  size_t frameCount;
  std::function<VoxelGrid(size_t)> grid;
  std::function<InsideTest(size_t)> test;
};

// Frame 0's centers: sampled, or given by the caller (checked against K).
LloydResult firstFrameCenters(const VoxelSet& voxels, const TrackingSettings& settings,
                              const Points* given, const Progress& progress) {
  if (!given) return lloydSample(voxels, settings.sampling, progress);
  const int K = settings.sampling.centers;
  if (given->rows() != K)
    throw Error("track: " + std::to_string(given->rows()) + " frame-0 centers given, expected " +
                std::to_string(K));
  LloydResult result;
  result.centers = *given;
  result.cell = assignToNearest(voxels.centers, result.centers);
  return result;
}

// Voxelizes and samples frame 0; the tracker starts after it.
FrameTracker startTracking(const GridSource& source, const TrackingSettings& settings,
                           const TrackingHooks& hooks, const Progress& progress,
                           TrackingResult& result) {
  auto t = Clock::now();
  const VoxelGrid grid = source.grid(0);
  result.insideTest[0] = source.test(0);
  result.seconds.voxelize += since(t);
  result.voxelSize = grid.spec().voxelSize;
  t = Clock::now();
  const VoxelSet voxels = trackedVoxels(grid, settings);
  const LloydResult sampled = firstFrameCenters(voxels, settings, hooks.firstCenters, progress);
  result.seconds.sample += since(t);
  result.centers[0] = sampled.centers;
  result.transforms[0].assign(static_cast<size_t>(settings.sampling.centers), RigidTransform{});
  result.frames[0].iterations = sampled.iterations;
  result.frames[0].uniformityEnergy = sampled.uniformityEnergy;
  result.frames[0].voxels = voxels.centers.rows();
  t = Clock::now();
  FrameTracker tracker(settings, sampled.centers,
                       cellMoments(voxels, sampled.cell, settings.sampling.centers));
  result.seconds.affinity += since(t);
  if (hooks.frameFinished) hooks.frameFinished(0, grid, result, tracker.checkpoint());
  return tracker;
}

FrameTracker resumeTracking(const TrackingCheckpoint& checkpoint, size_t frameCount,
                            const TrackingSettings& settings, TrackingResult& result) {
  if (checkpoint.framesDone > frameCount)
    throw Error("track: cannot resume: " + std::to_string(checkpoint.framesDone) +
                " finished frames for a sequence of " + std::to_string(frameCount));
  FrameTracker tracker(settings, checkpoint);
  const size_t done = checkpoint.framesDone;
  result.centers[0] = checkpoint.firstCenters;
  result.centers[done - 1] = checkpoint.previous;
  if (done >= 2) result.centers[done - 2] = checkpoint.beforePrevious;
  return tracker;
}

TrackingResult track(const GridSource& source, const TrackingSettings& settings,
                     const Progress& progress, const TrackingHooks& hooks) {
  const size_t frameCount = source.frameCount;
  if (frameCount == 0) throw Error("track: the sequence has no frames");
  TrackingResult result;
  result.insideTest.resize(frameCount);
  result.frames.resize(frameCount);
  result.centers.resize(frameCount);
  result.transforms.resize(frameCount);
  // Frame 0 (voxelizing and sampling) counts as a tenth of the run.
  const double share = frameCount > 1 ? 0.9 / static_cast<double>(frameCount - 1) : 0.0;
  const auto frameProgress = [&](size_t f) -> Progress {
    return [&progress, f, share](double within, std::string_view stage) {
      const double at = f == 0 ? 0.1 * within : 0.1 + share * (static_cast<double>(f - 1) + within);
      return !progress || progress(at, stage);
    };
  };

  if (!hooks.resume) report(progress, 0.0, "voxelizing");
  FrameTracker tracker = hooks.resume
                             ? resumeTracking(*hooks.resume, frameCount, settings, result)
                             : startTracking(source, settings, hooks, frameProgress(0), result);
  result.meanSpacing = tracker.meanSpacing();
  result.affinityPairs = tracker.affinityPairs();

  for (size_t f = tracker.framesDone(); f < frameCount; ++f) {
    report(frameProgress(f), 0.0, "tracking");
    auto t = Clock::now();
    const VoxelGrid grid = source.grid(f);
    result.insideTest[f] = source.test(f);
    if (result.voxelSize == 0) result.voxelSize = grid.spec().voxelSize;
    result.seconds.voxelize += since(t);
    TrackedFrame frame = tracker.advance(grid, frameProgress(f));
    result.seconds += frame.seconds;
    result.frames[f] = frame.stats;
    result.centers[f] = std::move(frame.centers);
    result.transforms[f] = std::move(frame.transforms);
    if (hooks.frameFinished) hooks.frameFinished(f, grid, result, tracker.checkpoint());
  }
  report(progress, 1.0, "tracking");
  return result;
}

}  // namespace

TrackingResult trackFrames(const FrameVoxelizer& voxelizer, const TrackingSettings& settings,
                           const Progress& progress, const TrackingHooks& hooks) {
  const GridSource source{voxelizer.frameCount(), [&](size_t f) { return voxelizer.voxelize(f); },
                          [&](size_t f) { return voxelizer.testFor(f); }};
  return track(source, settings, progress, hooks);
}

TrackingResult trackVoxels(const SequenceVoxels& voxels, const TrackingSettings& settings,
                           const Progress& progress, const TrackingHooks& hooks) {
  const GridSource source{voxels.grids.size(), [&](size_t f) { return voxels.grids[f]; },
                          [&](size_t f) { return voxels.testUsed[f]; }};
  TrackingResult result = track(source, settings, progress, hooks);
  result.seconds.voxelize = 0;  // done before
  return result;
}

TrackingResult trackSequence(const Sequence& sequence, const TrackingSettings& settings,
                             const Progress& progress) {
  if (sequence.frames.empty()) throw Error("track: the sequence has no frames");
  const FrameVoxelizer voxelizer(sequence, settings.voxelizer);
  return trackFrames(voxelizer, settings, progress);
}

}  // namespace tvm
