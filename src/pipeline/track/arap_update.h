#pragma once
// One step of the tracking update (SPEC §1 step 4) for every center at once: the weighted
// Kabsch fit of each center's affinity neighbourhood from the previous frame, the elastic
// target from frame 0's shape, and the closed-form minimiser
//   c = (p + β x̄ + λ r) / (1 + β + λ)
// of ½‖c − p‖² + ½β‖c − x̄‖² + ½λ‖c − r‖², over-relaxed.
#include <vector>

#include "pipeline/model/geometry.h"
#include "pipeline/track/affinity_graph.h"
#include "pipeline/track/tracking_settings.h"
#include "pipeline/track/voxel_cells.h"
#include "pipeline/track/voxel_grid.h"

namespace tvm {

// The positions the update reads; all K × 3.
struct ArapFrames {
  const Points& rest;      // frame 0 (the elastic term's shape)
  const Points& previous;  // the previous frame (the smoothness term's shape)
  const Points& current;   // this frame's centers before the step
};

struct ArapStep {
  Points next;                             // K × 3
  std::vector<RigidTransform> transforms;  // per center, previous → current neighbourhood
  double lastMove = 0;                     // largest center move (world units)
  double uniformityEnergy = 0;             // E_U = ½ Σ ‖c_i − x̄_i‖² before the step
  double smoothnessEnergy = 0;             // E_S = ½ Σ ‖c_i − p_i‖² before the step
};

// `cells` are the current centers' cells on `grid` (an empty cell has no data term: its
// center follows its neighbours). Deterministic: sums run in center order.
ArapStep arapStep(const ArapFrames& frames, const std::vector<CellMoments>& cells,
                  const AffinityGraph& graph, const VoxelGrid& grid,
                  const TrackingSettings& settings);

// The elastic target of center i: frame 0's center moved by its neighbourhood's weighted
// Kabsch fit from frame 0 to now, and its weight λ (faded by the fit's residual; 0 where the
// target is outside the volume: the shape changed there).
struct ElasticTarget {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double weight = 0;
};
ElasticTarget elasticTarget(int i, const Points& rest, const Points& current,
                            const AffinityGraph& graph, const VoxelGrid& grid,
                            const TrackingSettings& settings);

// Whether point p lies in an inside voxel of `grid`.
bool insideGrid(const VoxelGrid& grid, const Eigen::Vector3d& p);

}  // namespace tvm
