#pragma once
// Optional global refinement of a forward tracking (`tvm track --refine`, as the reference's
// later version): drop the most irregular centers — those whose trajectory runs close beside
// another's through the whole sequence, so the pair covers one center's share of the volume —
// then descend the ARAP energy forward and backward in time plus the uniformity energy over
// every frame at once:
//   E = Σ_f Σ_i ½ β ‖c_i^f − x̄_i^f‖² + ½ ‖c_i^f − p_i^{f←f−1}‖² + ½ ‖c_i^f − p_i^{f←f+1}‖²,
// p_i^{f←g} = R c_i^g + t with (R, t) the weighted Kabsch fit of i's neighbourhood from frame g
// to f. Each sweep visits the frames in order and moves every center to the minimiser of its
// terms with the others fixed, c = (β x̄ + Σ p)/(β + #p). Frame 1 no longer lags (its
// backward term comes from frame 2) and drift is pulled back by both neighbours in time.
#include <vector>

#include "pipeline/model/geometry.h"
#include "pipeline/model/progress.h"
#include "pipeline/track/tracking_settings.h"
#include "pipeline/track/voxelizer.h"

namespace tvm {

struct RefinementResult {
  std::vector<Points> centers;                          // per frame, kept centers only
  std::vector<std::vector<RigidTransform>> transforms;  // per frame, from the previous
  std::vector<int> kept;     // for every output center, its index in the input
  std::vector<int> dropped;  // input indices dropped
  int sweeps = 0;
  double lastMove = 0;                       // largest center move of the last sweep
  double energyBefore = 0, energyAfter = 0;  // E after dropping, before and after the descent
  double seconds = 0;
};

// tracking.json's "refinement" record of a run.
nlohmann::json toJson(const RefinementResult& result);

// `centers[f]` are frame f's tracked centers (K × 3, the same K in all), `voxels` the grids
// they were tracked on; `settings` gives β and the affinity falloffs. Throws Error when the
// counts disagree, Cancelled when `progress` returns false.
RefinementResult refineTracking(const SequenceVoxels& voxels, const std::vector<Points>& centers,
                                const TrackingSettings& settings,
                                const RefinementOptions& options = {},
                                const Progress& progress = {});

}  // namespace tvm
