// The edit session's rigid per-center motions, and each moved center's rotation from its
// neighbourhood's motion under dual-quaternion blending.
#include "pipeline/edit/edit_session_internals.h"

namespace tvm {

using edit_session_detail::conjugated;
using edit_session_detail::isIdentity;
using edit_session_detail::sameBits;

void EditSession::Impl::estimateRotations(int g, const Points& before,
                                          std::span<const Eigen::RowVector3f> shifts,
                                          const CenterState& state, FrameDelta& delta) const {
  const Points& c0 = *original_.frames[g].centers;
  Points shift = Points::Zero(c0.rows(), 3);
  for (size_t i = 0; i < delta.centers.size(); ++i)
    shift.row(delta.centers[i]) = shifts[i];
  const std::vector<Eigen::Quaternionf> turns =
      neighbourhoodRotations(c0, frameBinding(g).centerGrid(), before, shift, delta.centers);
  bool anyTurn = false;
  for (const Eigen::Quaternionf& q : turns)
    anyTurn = anyTurn || !sameBits(q, Eigen::Quaternionf::Identity());
  if (!anyTurn) return;  // a rigid shift: rotations stay exactly as they were
  for (size_t i = 0; i < delta.centers.size(); ++i) {
    const Eigen::Quaternionf& r = state.rotations[delta.centers[i]];
    delta.rotationsBefore.push_back(r);
    delta.rotationsAfter.push_back(
        sameBits(turns[i], Eigen::Quaternionf::Identity()) ? r : (turns[i] * r).normalized());
  }
}

FrameDelta EditSession::Impl::rigidPerCenterFrame(int g, const Stroke& stroke, const Prepared& p,
                                                  const CenterState& state) const {
  const auto& op = std::get<RigidPerCenter>(stroke.operation);
  FrameDelta delta;
  delta.frame = g;
  const float window = static_cast<float>(p.window[g]);
  if (window == 0) return delta;
  const Points& c0 = *original_.frames[g].centers;
  const Points positions = state.positions(c0);
  std::vector<Eigen::RowVector3f> after;  // collected, then copied once
  const int k = centerCount();
  const size_t n = op.centers.size();

  // Each listed center's motion in this frame.
  std::vector<DualQuaternion> motions(n);
  for (size_t i = 0; i < n; ++i)
    motions[i] = p.perCenterCarry[i].empty()
                     ? op.motions[i].normalized()
                     : conjugated(op.motions[i].normalized(), p.perCenterCarry[i][g]);
  std::vector<char> locked(k, 0);
  for (int32_t c : stroke.brush.locked)
    locked[c] = 1;

  std::vector<DualQuaternion> blendMotions(n + 1);
  std::vector<float> blendWeights(n + 1);
  std::vector<float> distance(n);
  for (int j = 0; j < k; ++j) {
    if (locked[j]) continue;
    float w = stroke.brush.strength * window;
    if (!stroke.brush.paint.empty()) w *= stroke.brush.paint[j];
    if (w == 0) continue;
    const Eigen::Vector3f pj = positions.row(j).transpose();
    DualQuaternion motion;
    if (p.listed[j]) {
      const auto it = std::find(op.centers.begin(), op.centers.end(), j);
      motion = motions[it - op.centers.begin()];
    } else {
      // Free centers follow the listed ones, nearer ones more: the brush falloff of the
      // distance beyond the nearest listed center, so the nearest always weighs 1 (no
      // underflow) and a compact falloff leaves centers near the anchors exactly still.
      float nearest = std::numeric_limits<float>::infinity();
      for (size_t i = 0; i < n; ++i) {
        distance[i] = (positions.row(op.centers[i]).transpose() - pj).norm();
        nearest = std::min(nearest, distance[i]);
      }
      for (size_t i = 0; i < n; ++i) {
        blendMotions[i] = motions[i];
        const float wi = stroke.brush.falloff.weight(distance[i] - nearest);
        blendWeights[i] = wi < stroke.brush.negligible ? 0.0f : wi;
      }
      motion = blend(std::span(blendMotions).first(n), std::span(blendWeights).first(n));
    }
    if (w != 1.0f) {
      blendMotions[0] = DualQuaternion::identity();
      blendMotions[1] = motion;
      blendWeights[0] = 1.0f - w;
      blendWeights[1] = w;
      motion = blend(std::span(blendMotions).first(2), std::span(blendWeights).first(2));
    }
    if (isIdentity(motion)) continue;
    const Eigen::RowVector3f offset = motion.apply(pj).transpose() - c0.row(j);
    const Eigen::Quaternionf rotation = (motion.real * state.rotations[j]).normalized();
    if (sameBits(offset, state.offsets.row(j)) && sameBits(rotation, state.rotations[j])) continue;
    delta.centers.push_back(j);
    after.push_back(offset);
    delta.rotationsAfter.push_back(rotation);
  }
  delta.offsetsAfter.resize(delta.centers.size(), 3);
  delta.offsetsBefore.resize(delta.centers.size(), 3);
  for (size_t i = 0; i < delta.centers.size(); ++i) {
    delta.offsetsAfter.row(i) = after[i];
    delta.offsetsBefore.row(i) = state.offsets.row(delta.centers[i]);
    delta.rotationsBefore.push_back(state.rotations[delta.centers[i]]);
  }
  return delta;
}

}  // namespace tvm
