#include "pipeline/edit/surface_deformer.h"

#include <array>
#include <cassert>
#include <string>

#include "pipeline/model/error.h"

namespace tvm {
namespace {

// v + δ_0 + Σ_{i≥1} w_i (δ_i − δ_0): equal to v + Σ w_i δ_i when Σ w_i = 1, and exact when
// every δ_i is the same (the differences vanish), so a rigid shift moves vertices exactly.
Eigen::Vector3f linear(const Eigen::Vector3f& v0, std::span<const int32_t> centers,
                       std::span<const float> weights, const Points& offsets) {
  const Eigen::Vector3f base = offsets.row(centers[0]).transpose();
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  for (size_t i = 1; i < centers.size(); ++i)
    sum += weights[i] * (offsets.row(centers[i]).transpose() - base);
  return v0 + (base + sum);
}

}  // namespace

const EnumNames<Blending>& blendingNames() {
  static constexpr EnumName<Blending> kNames[] = {{Blending::Linear, "linear"},
                                                  {Blending::DualQuaternion, "dual-quaternion"}};
  static constexpr EnumNames<Blending> kTable{"blending", kNames, {}};
  return kTable;
}

std::string_view toString(Blending blending) {
  return blendingNames().name(blending);
}

Blending blendingFromString(std::string_view name) {
  return blendingNames().parse(name);
}

std::vector<DualQuaternion> centerMotions(const Points& originalCenters, const CenterState& state) {
  std::vector<DualQuaternion> motions(state.size());
  for (int i = 0; i < state.size(); ++i) {
    const Eigen::Vector3f c = originalCenters.row(i).transpose();
    const Eigen::Quaternionf& r = state.rotations[i];
    motions[i] = DualQuaternion::fromRigid(r, c + state.offsets.row(i).transpose() - (r * c));
  }
  return motions;
}

Eigen::Vector3f deformVertex(const Eigen::Vector3f& original, std::span<const int32_t> centers,
                             std::span<const float> weights, const CenterState& state,
                             std::span<const DualQuaternion> motions, Blending blending) {
  bool anyRotation = false;
  if (blending == Blending::DualQuaternion)
    for (int32_t c : centers)
      anyRotation = anyRotation || state.rotated(c);
  // Pure translations: the dual-quaternion blend of translations is their linear blend.
  if (!anyRotation) return linear(original, centers, weights, state.offsets);
  std::array<DualQuaternion, 64> local;
  const size_t m = std::min(centers.size(), local.size());
  for (size_t i = 0; i < m; ++i)
    local[i] = motions[centers[i]];
  const DualQuaternion q =
      blend(std::span<const DualQuaternion>(local.data(), m), weights.first(m));
  return q.apply(original);
}

void deformVertices(const Points& originalVertices, const SurfaceBinding& binding,
                    const CenterState& state, std::span<const DualQuaternion> motions,
                    Blending blending, std::span<const int32_t> vertices, Points& out) {
  assert(out.rows() == originalVertices.rows());
  assert(blending == Blending::Linear || static_cast<int>(motions.size()) == state.size());
  const int n = vertices.empty() ? static_cast<int>(originalVertices.rows())
                                 : static_cast<int>(vertices.size());
  for (int k = 0; k < n; ++k) {
    const int v = vertices.empty() ? k : vertices[k];
    out.row(v) = deformVertex(originalVertices.row(v).transpose(), binding.centersOf(v),
                              binding.weightsOf(v), state, motions, blending)
                     .transpose();
  }
}

}  // namespace tvm
