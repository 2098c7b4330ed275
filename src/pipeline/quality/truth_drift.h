#pragma once
// Drift from true center trajectories: a tracker's centers against centers known to follow
// the same material in every frame — given (bcn's ground-truth centers) or carried from
// frame 0 by a surface whose vertex v is the same material point in every frame (bcn's
// `dyn/` meshes). Also how far the last frame's centers are from the first's, which is the
// loop-closure error of a clip whose last frame repeats its first.
#include <vector>

#include "pipeline/model/geometry.h"

namespace tvm {

// Truth trajectories for `firstCenters` (K × 3, in the surface's frame 0): center i follows
// the rigid fit (Kabsch) from frame 0 to frame f of the surface vertices within `rings` edges
// of its nearest vertex of its own part (in sight: the segment crosses no triangle of frame
// 0's surface, and facing away from it), so a center where two parts touch (a hand on a hip)
// follows its own part. The surface must be closed and consistently oriented.
// `surfaces` have one vertex layout; throws Error when their vertex counts differ.
std::vector<Points> carryBySurface(const Points& firstCenters, const std::vector<Mesh>& surfaces,
                                   int rings = 2);

struct TruthDrift {
  std::vector<double> rms;          // per frame, RMS over centers of ‖c_i^f − t_i^f‖
  std::vector<double> worst;        // per frame, max over centers
  std::vector<double> centerWorst;  // per center, max over frames
  double maxRms = 0;                // worst frame's RMS
  int worstFrame = 0;
};

// Throws Error when the frame or center counts differ.
TruthDrift measureTruthDrift(const std::vector<Points>& tracked, const std::vector<Points>& truth);

struct LoopClosure {
  double rms = 0, worst = 0;  // over centers, ‖c_i^last − c_i^0‖
};
LoopClosure loopClosure(const Points& first, const Points& last);

}  // namespace tvm
