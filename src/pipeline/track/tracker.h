#pragma once
// As-rigid-as-possible volume tracking (SPEC §1): voxelize every frame, sample frame 0 by
// Lloyd iterations, then track frame by frame — linear extrapolation, then alternating
// voxel-to-center assignment, weighted Kabsch per center over its affinity neighbourhood and
// the closed-form update c = (p + β x̄)/(1 + β) — and update the affinities from the motion.
#include <functional>
#include <vector>

#include "pipeline/model/progress.h"
#include "pipeline/model/sequence.h"
#include "pipeline/track/tracking_settings.h"
#include "pipeline/track/voxel_cells.h"
#include "pipeline/track/voxelizer.h"

namespace tvm {

struct StageSeconds {
  double voxelize = 0, sample = 0, assign = 0, kabsch = 0, affinity = 0;
  double total() const { return voxelize + sample + assign + kabsch + affinity; }
  StageSeconds& operator+=(const StageSeconds& o) {
    voxelize += o.voxelize, sample += o.sample, assign += o.assign, kabsch += o.kabsch,
        affinity += o.affinity;
    return *this;
  }
};

struct FrameStats {
  int iterations = 0;
  double lastMove = 0;          // largest center move of the last iteration (world units)
  double uniformityEnergy = 0;  // E_U = ½ Σ ‖c_i − x̄_i‖²
  double smoothnessEnergy = 0;  // E_S = ½ Σ ‖c_i − p_i‖²
  int64_t voxels = 0;
};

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

// Everything tracking needs to continue after its last finished frame (`tvm track --resume`):
// with the same settings and sequence, continuing from it gives the same centers as an
// uninterrupted run.
struct TrackingCheckpoint {
  size_t framesDone = 0;               // frames 0 … framesDone − 1 are finished
  Points firstCenters;                 // frame 0 (the affinity pairs come from it)
  Points previous;                     // frame framesDone − 1
  Points beforePrevious;               // frame framesDone − 2 (frame 0 when framesDone = 1)
  std::vector<float> affinityFilter;   // the filtered motion affinity per pair
  std::vector<CellMoments> lastCells;  // frame framesDone − 1's cells, with second moments
};

struct TrackingHooks {
  // Called after every finished frame with its grid, the result so far and the checkpoint
  // to continue from after it.
  std::function<void(size_t frame, const VoxelGrid& grid, const TrackingResult& result,
                     const TrackingCheckpoint& checkpoint)>
      frameFinished;
  const TrackingCheckpoint* resume = nullptr;  // continue after resume->framesDone frames
};

// Tracks, voxelizing each frame when it is reached. Throws Error on an empty sequence, too
// few voxels for K centers or a checkpoint that does not fit; Cancelled when `progress`
// returns false (the frames finished before stay reported).
TrackingResult trackFrames(const FrameVoxelizer& voxelizer, const TrackingSettings& settings,
                           const Progress& progress = {}, const TrackingHooks& hooks = {});

// Tracks on precomputed voxels (`voxels.grids`, one per frame).
TrackingResult trackVoxels(const SequenceVoxels& voxels, const TrackingSettings& settings,
                           const Progress& progress = {});

// Voxelizes then tracks (trackFrames without hooks).
TrackingResult trackSequence(const Sequence& sequence, const TrackingSettings& settings,
                             const Progress& progress = {});

}  // namespace tvm
