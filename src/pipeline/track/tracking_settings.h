#pragma once
// Every parameter of volume tracking, with the published defaults, and their JSON form for
// tracking.json (so a run can be reproduced from its output folder).
#include <nlohmann/json.hpp>

#include "pipeline/track/lloyd_sampling.h"
#include "pipeline/track/voxelizer.h"

namespace tvm {

enum class AffinityFilter {
  Iir,  // ã^f = α a^m + (1 − α) ã^{f−1} (SPEC §1.3)
  Min   // ã^f = min(ã^{f−1}, a^m): a pair that once moved apart stays apart
};

struct TrackingSettings {
  VoxelizerOptions voxelizer;
  LloydOptions sampling;
  double beta = 1.0;  // data term weight in c = (p + β x̄)/(1 + β)
  // c ← c + ω (target − c). The published update is ω = 1; on near-symmetric shapes (the
  // rotating pent) the volume barely resists a turn, centers creep after it and frame 1
  // lags by most of the turn (as in the reference's output). ω = 1.8, as the reference's
  // Lloyd uses, halves that lag and stops the later overshoot.
  double overRelaxation = 1.8;
  int maxIterations = 50;         // per frame
  double convergence = 0.05;      // stop when no center moves more than this × voxel size
  double mu = 0.001;              // affinity cutoff
  double proximityFalloff = 1.0;  // ρ_p (proximity falls to ½) / mean center spacing
  double motionFalloff = 0.5;     // ρ_m (motion affinity falls to 0.01) / mean center spacing
  double alpha = 0.01;            // temporal filter
  AffinityFilter filter = AffinityFilter::Iir;
};

nlohmann::json toJson(const TrackingSettings& settings);

}  // namespace tvm
