#pragma once
// Sparse affinities w_ij between centers (SPEC §1 step 3): proximity in the previous frame
// times a temporally filtered motion affinity. Pairs are those whose frame-0 proximity is at
// least μ; their weights change every frame, the pair set does not.
#include <span>
#include <vector>

#include "pipeline/model/geometry.h"
#include "pipeline/track/tracking_settings.h"
#include "pipeline/track/voxel_cells.h"

namespace tvm {

// Mean distance from a center to its nearest other center.
double meanCenterSpacing(const Points& centers);

// d_i(A, B)² = mean over the cell's voxels v of ‖A(v) − B(v)‖², from the cell's moments.
double motionDistanceSquared(const RigidTransform& a, const RigidTransform& b,
                             const CellMoments& cell);

class AffinityGraph {
 public:
  // `spacing` is the mean center spacing the falloff distances are relative to.
  AffinityGraph(const Points& firstCenters, double spacing, const TrackingSettings& settings);

  int size() const { return static_cast<int>(start_.size()) - 1; }
  // Center i's neighbours (itself first) and their current weights w_ij ≥ μ.
  std::span<const int> neighbours(int i) const;
  std::span<const float> weights(int i) const;
  int64_t pairCount() const { return static_cast<int64_t>(neighbour_.size()); }

  // w_ij = a^p_ij(previous) · ã_ij, weights under μ dropped (set to 0).
  void updateWeights(const Points& previous);
  // Filters in the motion affinity of the transforms from the previous frame, whose cells
  // (`cells`, one per center) are those of the previous frame.
  void updateMotion(const std::vector<RigidTransform>& transforms,
                    const std::vector<CellMoments>& cells);

  // The filtered motion affinity ã per pair: with the frame-0 centers, all the state a
  // resumed run needs. The restored list must have pairCount() entries.
  const std::vector<float>& filterState() const { return filtered_; }
  void restoreFilterState(const std::vector<float>& filtered) { filtered_ = filtered; }

 private:
  TrackingSettings settings_;
  double sigmaP_, sigmaM_;
  std::vector<int> start_, neighbour_;
  std::vector<float> filtered_, weight_;  // ã_ij and w_ij per pair
};

}  // namespace tvm
