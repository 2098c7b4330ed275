#pragma once
// The brush: how an edit spreads within a frame. The weight of center j is
//   strength · paint_j · falloff(‖A (c_j − o)‖) · affinity_j   (0 for locked centers),
// with o the brush origin (the effector; the nearest origin when there are several) and A
// the anisotropy (identity: round; see elongatedAlong for elongated features).
#include <Eigen/Core>
#include <span>
#include <vector>

#include "pipeline/edit/falloff.h"
#include "pipeline/model/geometry.h"

namespace tvm {

struct Brush {
  Falloff falloff = Falloff::gaussianRadius(1.0);
  Eigen::Matrix3f anisotropy = Eigen::Matrix3f::Identity();
  float strength = 1.0f;        // a tablet's pressure scales it
  std::vector<float> paint;     // per-center weights in [0, 1]; empty: all 1
  std::vector<int32_t> locked;  // centers that never move
  bool affinityAware = false;   // multiply by the effector's trajectory affinity
  // Weights below this are 0, so a smooth falloff still touches a bounded region (a
  // Gaussian's 1e-6 is at 1.73 radii; moving a center by 1e-6 of the edit is invisible).
  float negligible = 1e-6f;
  // No folded surfaces: a motion steep enough to fold space within the brush is applied as
  // a flow of small steps, each re-spread from where the effector has got to, so the result
  // stays smooth (fold_guard.h). Off in strokes from before it existed.
  bool noFold = false;
};

// A metric stretching the brush `factor` times along `axis` (unit): distances along the
// axis count 1/factor as much, so the region reaches factor × the radius that way.
Eigen::Matrix3f elongatedAlong(const Eigen::Vector3f& axis, float factor);

// Spread weights of every center (#K × 3 current positions) into `weights` (size K).
// `affinity` is empty or one value per center in [0, 1] (used when brush.affinityAware).
// Throws Error when paint or locked do not fit K.
void spreadWeights(const Points& centers, std::span<const Eigen::Vector3f> origins,
                   const Brush& brush, std::span<const float> affinity,
                   std::vector<float>& weights);

// The brush radius a sequence starts with (the workstation's brush, `tvm edit` without
// --radius): three mean center spacings (TrajectoryAffinity::spacing), so the default
// reaches about the same neighbours on a sequence in millimetres as on one in metres.
double defaultBrushRadius(double meanSpacing);

// Throws Error naming the problem when the brush does not fit K centers.
void validateBrush(const Brush& brush, int centers);

}  // namespace tvm
