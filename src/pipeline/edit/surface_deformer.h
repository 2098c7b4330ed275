#pragma once
// Deformed surface vertices from a binding and the current center state:
//   linear (published):  v̂ = v + Σ w̄_i δ_i                   (δ_i the center offsets)
//   dual quaternion:     v̂ = DQB(w̄_i, T_i)(v),  T_i(x) = R_i (x − c_i) + c_i + δ_i
// Both are a pure function of (v, binding, state), so recomputing a vertex after undo gives
// the same bits, and vertices whose centers did not move are never touched.
#include <span>
#include <string_view>
#include <vector>

#include "pipeline/edit/center_state.h"
#include "pipeline/edit/dual_quaternion.h"
#include "pipeline/edit/surface_binding.h"
#include "pipeline/model/enum_names.h"

namespace tvm {

enum class Blending {
  Linear,         // translations only (SPEC §2.4); rotations of centers are ignored
  DualQuaternion  // per-center rigid motions, signs aligned before blending
};

const EnumNames<Blending>& blendingNames();
std::string_view toString(Blending blending);
Blending blendingFromString(std::string_view name);  // throws Error

// Per-center rigid motions T_i of a state (for Blending::DualQuaternion).
std::vector<DualQuaternion> centerMotions(const Points& originalCenters, const CenterState& state);

// One vertex's deformed position from its original position and binding entries (centers
// and weights as in SurfaceBinding). The rule deformVertices applies to every vertex.
Eigen::Vector3f deformVertex(const Eigen::Vector3f& original, std::span<const int32_t> centers,
                             std::span<const float> weights, const CenterState& state,
                             std::span<const DualQuaternion> motions, Blending blending);

// Writes the deformed positions of the listed vertices (all when `vertices` is empty) into
// `out` (#V × 3, already sized). `motions` is centerMotions(...) for DualQuaternion, and may
// be empty for Linear. A vertex whose bound centers all have zero offsets and no rotation
// gets exactly its original position; equal offsets δ give exactly fl(v + δ).
void deformVertices(const Points& originalVertices, const SurfaceBinding& binding,
                    const CenterState& state, std::span<const DualQuaternion> motions,
                    Blending blending, std::span<const int32_t> vertices, Points& out);

}  // namespace tvm
