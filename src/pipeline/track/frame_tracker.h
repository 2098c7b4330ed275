#pragma once
// Tracks the centers one frame at a time (SPEC §1 step 4): from the last finished frame,
// linear extrapolation, then alternating voxel-to-center assignment and the ARAP update
// (arap_update.h) until no center moves more than the convergence threshold, then the
// affinities are updated with the frame's motion. Its whole state is the checkpoint, so a
// run continued from a saved checkpoint gives the same centers as an uninterrupted one.
#include <vector>

#include "pipeline/model/geometry.h"
#include "pipeline/model/progress.h"
#include "pipeline/track/affinity_graph.h"
#include "pipeline/track/tracking_settings.h"
#include "pipeline/track/voxel_cells.h"
#include "pipeline/track/voxel_grid.h"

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

// Everything tracking needs to continue after its last finished frame (`tvm track --resume`).
struct TrackingCheckpoint {
  size_t framesDone = 0;               // frames 0 … framesDone − 1 are finished
  Points firstCenters;                 // frame 0 (the affinity pairs come from it)
  Points previous;                     // frame framesDone − 1
  Points beforePrevious;               // frame framesDone − 2 (frame 0 when framesDone = 1)
  std::vector<float> affinityFilter;   // the filtered motion affinity per pair
  std::vector<CellMoments> lastCells;  // frame framesDone − 1's cells, with second moments
};

struct TrackedFrame {
  Points centers;                          // K × 3
  std::vector<RigidTransform> transforms;  // per center, from the previous frame
  FrameStats stats;
  StageSeconds seconds;  // assign, kabsch, affinity
};

// The largest center move (world units) at which a tracked frame counts as converged: the
// convergence setting × voxel size, in the published update's units (1 + β). An elastic term
// added to the update enlarges its denominator, so the same move is a larger gradient there
// and frames would stop short of their minimum; blended, the denominator is the published one.
double convergenceThreshold(const TrackingSettings& settings, double voxelSize);

// The inside voxels tracking works on: the grid's, without components smaller than
// settings.debrisCells mean cells (voxel_components.h).
VoxelSet trackedVoxels(const VoxelGrid& grid, const TrackingSettings& settings);

class FrameTracker {
 public:
  // After frame 0: its centers and their cells (with second moments) in frame 0's voxels.
  FrameTracker(const TrackingSettings& settings, const Points& firstCenters,
               std::vector<CellMoments> firstCells);
  // Continues from a checkpoint. Throws Error when it does not fit the settings.
  FrameTracker(const TrackingSettings& settings, const TrackingCheckpoint& checkpoint);

  // Tracks frame framesDone() on its voxels and makes it the last finished frame.
  TrackedFrame advance(const VoxelGrid& grid, const Progress& progress = {});

  const TrackingCheckpoint& checkpoint() const { return state_; }
  size_t framesDone() const { return state_.framesDone; }
  double meanSpacing() const { return meanSpacing_; }
  int64_t affinityPairs() const { return graph_.pairCount(); }

 private:
  int centerCount() const { return static_cast<int>(state_.firstCenters.rows()); }

  // The first guess of the next frame's centers from the last two finished frames.
  Points predicted() const;
  // Iterates assignment and ARAP step from `centers` until no center moves more than the
  // threshold or the frame's iteration cap; returns the frame's centers.
  Points relax(Points centers, IncrementalAssignment& assignment, const VoxelGrid& grid,
               const Progress& progress, TrackedFrame& out);

  TrackingSettings settings_;
  TrackingCheckpoint state_;
  double meanSpacing_;
  AffinityGraph graph_;
};

}  // namespace tvm
