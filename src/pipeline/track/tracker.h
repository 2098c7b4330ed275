#pragma once
// As-rigid-as-possible volume tracking (SPEC §1): voxelize every frame, sample frame 0 by
// Lloyd iterations, then track frame by frame — linear extrapolation, then alternating
// voxel-to-center assignment, weighted Kabsch per center over its affinity neighbourhood and
// the closed-form update c = (p + β x̄)/(1 + β) — and update the affinities from the motion.
#include <vector>

#include "pipeline/model/progress.h"
#include "pipeline/model/sequence.h"
#include "pipeline/track/tracking_settings.h"
#include "pipeline/track/voxelizer.h"

namespace tvm {

struct StageSeconds {
  double voxelize = 0, sample = 0, assign = 0, kabsch = 0, affinity = 0;
  double total() const { return voxelize + sample + assign + kabsch + affinity; }
};

struct FrameStats {
  int iterations = 0;
  double lastMove = 0;          // largest center move of the last iteration (world units)
  double uniformityEnergy = 0;  // E_U = ½ Σ ‖c_i − x̄_i‖²
  double smoothnessEnergy = 0;  // E_S = ½ Σ ‖c_i − p_i‖²
  int64_t voxels = 0;
};

struct TrackingResult {
  std::vector<Points> centers;  // per frame, K × 3
  std::vector<std::vector<RigidTransform>>
      transforms;  // per frame, from the previous (frame 0: identity)
  std::vector<FrameStats> frames;
  std::vector<InsideTest> insideTest;  // per frame
  double voxelSize = 0;
  double meanSpacing = 0;
  int64_t affinityPairs = 0;
  StageSeconds seconds;
};

// Tracks on precomputed voxels (`voxels.grids`, one per frame).
TrackingResult trackVoxels(const SequenceVoxels& voxels, const TrackingSettings& settings,
                           const Progress& progress = {});

// Voxelizes then tracks. Throws Error on an empty sequence or too few voxels for K centers,
// Cancelled when `progress` returns false.
TrackingResult trackSequence(const Sequence& sequence, const TrackingSettings& settings,
                             const Progress& progress = {});

}  // namespace tvm
