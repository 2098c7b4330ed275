#pragma once
// As-rigid-as-possible volume tracking (SPEC §1): voxelize every frame, sample frame 0 by
// Lloyd iterations, then track frame by frame (frame_tracker.h).
#include <functional>
#include <vector>

#include "pipeline/model/progress.h"
#include "pipeline/model/sequence.h"
#include "pipeline/track/frame_tracker.h"
#include "pipeline/track/tracking_settings.h"
#include "pipeline/track/voxel_cells.h"
#include "pipeline/track/voxelizer.h"

namespace tvm {

struct TrackingResult {
  std::vector<Points> centers;  // per frame, K × 3 (a resumed run: empty before the resume)
  std::vector<std::vector<RigidTransform>>
      transforms;  // per frame, from the previous (frame 0: identity)
  std::vector<FrameStats> frames;
  std::vector<InsideTest> insideTest;  // per frame
  double voxelSize = 0;
  double meanSpacing = 0;
  int64_t affinityPairs = 0;
  StageSeconds seconds;
};

struct TrackingHooks {
  // Called after every finished frame with its grid, the result so far and the checkpoint
  // to continue from after it.
  std::function<void(size_t frame, const VoxelGrid& grid, const TrackingResult& result,
                     const TrackingCheckpoint& checkpoint)>
      frameFinished;
  const TrackingCheckpoint* resume = nullptr;  // continue after resume->framesDone frames
  // Frame 0's centers given (K × 3) instead of sampled: e.g. a known sampling to compare
  // trackers from, or ground truth.
  const Points* firstCenters = nullptr;
};

// Tracks, voxelizing each frame when it is reached. Throws Error on an empty sequence, too
// few voxels for K centers or a checkpoint that does not fit; Cancelled when `progress`
// returns false (the frames finished before stay reported).
TrackingResult trackFrames(const FrameVoxelizer& voxelizer, const TrackingSettings& settings,
                           const Progress& progress = {}, const TrackingHooks& hooks = {});

// Tracks on precomputed voxels (`voxels.grids`, one per frame).
TrackingResult trackVoxels(const SequenceVoxels& voxels, const TrackingSettings& settings,
                           const Progress& progress = {}, const TrackingHooks& hooks = {});

// Voxelizes then tracks (trackFrames without hooks).
TrackingResult trackSequence(const Sequence& sequence, const TrackingSettings& settings,
                             const Progress& progress = {});

}  // namespace tvm
