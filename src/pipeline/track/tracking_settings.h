#pragma once
// Every parameter of volume tracking, with the published defaults, and their JSON form for
// tracking.json (so a run can be reproduced from its output folder).
#include <nlohmann/json.hpp>
#include <optional>

#include "pipeline/track/lloyd_sampling.h"
#include "pipeline/track/voxelizer.h"

namespace tvm {

enum class AffinityFilter {
  Iir,  // ã^f = α a^m + (1 − α) ã^{f−1} (SPEC §1.3)
  Min   // ã^f = min(ã^{f−1}, a^m): a pair that once moved apart stays apart
};

// "iir", "min".
const EnumNames<AffinityFilter>& affinityFilterNames();
std::string_view toString(AffinityFilter filter);
AffinityFilter affinityFilterFromString(std::string_view name);  // throws Error

// The optional global refinement after forward tracking (refinement.h).
struct RefinementOptions {
  // A center is irregular when its nearest-trajectory distance is below this fraction of
  // the median; at most maxDropFraction of the centers are dropped, the closest pairs first.
  double dropBelow = 0.5;
  double maxDropFraction = 0.02;
  int sweeps = 8;
  double tolerance = 0.05;  // stop when no center moved more than this × voxel size
};

struct TrackingSettings {
  VoxelizerOptions voxelizer;
  LloydOptions sampling;
  double beta = 1.0;  // data term weight in c = (p + β x̄ + λ r)/(1 + β + λ)
  // λ, the weight of the elastic ARAP term E_R = ½ Σ ‖c_i − r_i‖², r_i = frame 0's c_i moved
  // by the weighted Kabsch fit of its neighbourhood from frame 0 to the current frame
  // (dropped for a center whose r_i is outside the volume: the shape changed there).
  // E_S (ARAP to the previous frame) is plastic: whatever voxel noise a frame's cells give
  // becomes the next frame's rest shape, so the local shape random-walks and the centers
  // carry it (on pent, remeshing moves corners by up to 2 voxels a frame). E_R pulls each
  // neighbourhood back to frame 0's (Lloyd-relaxed) shape up to a rigid motion, so noise does
  // not accumulate. λ = 0 is the published method. On pent 256/1000, λ = 3: the trajectories'
  // residual beyond 10 PCA components 0.000292 % -> 0.000024 % (reference 0.000031 %), the
  // deviation from the true rotation 0.0084 -> 0.0030 RMS; DFU 0.049 -> 0.052 (frame 0's
  // sampling has 0.050: the plastic update keeps relaxing, the elastic one keeps frame 0's).
  double restShapeWeight = 3.0;
  // The elastic term holds where a neighbourhood kept frame 0's shape, and lets go where it
  // really deforms (a bending joint, flesh): its weight is λ exp(−(e/τ)²), e the weighted
  // RMS residual of the neighbourhood's rigid fit from frame 0, τ this many voxels — the
  // scale of the voxel noise the term is there to remove. Without it, on the generated
  // humanoid the rigid pull doubled irregularity and raised DFU by two thirds.
  double restShapeTolerance = 0.75;
  // How the elastic term enters the update: added as a third term (false: c = (p + β x̄ + λ r)
  // / (1 + β + λ), which shrinks the data term's share as λ grows), or blended into the shape
  // prior (true: c = ((p + λ r)/(1 + λ) + β x̄)/(1 + β), the data term keeps its share).
  bool restShapeBlend = true;
  // c ← c + ω (target − c). The published update is ω = 1; on near-symmetric shapes (the
  // rotating pent) the volume barely resists a turn, centers creep after it and frame 1
  // lags by most of the turn (as in the reference's output). ω = 1.8, as the reference's
  // Lloyd uses, halves that lag and stops the later overshoot.
  double overRelaxation = 1.8;
  // Anderson acceleration of each frame's iteration (anderson_mixer.h): how many earlier
  // steps it combines; 0 is the published plain iteration, over-relaxed by ω above. With it
  // the iteration is the plain (ω = 1) map, mixed.
  int andersonDepth = 0;
  // The first guess of a frame: each center moved by its neighbourhood's rigid motion of the
  // last frame (true), or by its own last displacement (false, the published extrapolation).
  bool rigidExtrapolation = false;
  // Components of inside voxels smaller than this many mean cells (frame's voxels / K) are
  // a scan's debris and are left out of tracking (voxel_components.h); 0 keeps everything.
  double debrisCells = 0.5;
  int maxIterations = 50;  // per frame
  // Frame 1 (no earlier motion to extrapolate): on the rotating pent 50 iterations leave it
  // 2.4° behind, and the lag takes ~8 frames to wear off; it converges in ~90.
  int maxIterationsFirstStep = 200;
  double convergence = 0.05;      // stop when no center moves more than this × voxel size
  double mu = 0.001;              // affinity cutoff
  double proximityFalloff = 1.0;  // ρ_p (proximity falls to ½) / mean center spacing
  double motionFalloff = 0.5;     // ρ_m (motion affinity falls to 0.01) / mean center spacing
  double alpha = 0.01;            // temporal filter
  AffinityFilter filter = AffinityFilter::Iir;
  std::optional<RefinementOptions> refinement;  // `--refine`: none by default
};

// The most a tracking.json (a file anyone may have written) may ask for; beyond is a damaged
// file, refused before a run sizes anything from it. 4096³ voxels are 8.6 GB of bits (the
// default grid is 512), a million centers a hundred times the usual.
constexpr int kMaxGrid = 4096;
constexpr int kMaxCenters = 1000000;
constexpr int kMaxIterations = 1000000;

nlohmann::json toJson(const RefinementOptions& options);
nlohmann::json toJson(const TrackingSettings& settings);
// The inverse of toJson (a run's settings read back from its tracking.json). Throws
// nlohmann::json::exception on a missing or mistyped field, Error on an unknown name or a
// count out of its range (the limits above).
TrackingSettings trackingSettingsFromJson(const nlohmann::json& json);

}  // namespace tvm
