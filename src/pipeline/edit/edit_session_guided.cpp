// The edit session's flowed, anchored and no-fold strokes, frame by frame.
#include "pipeline/edit/edit_session_internals.h"

namespace tvm {

using edit_session_detail::sameBits;

FrameDelta EditSession::Impl::guidedDelta(int g, const Stroke& stroke, const Prepared& p,
                                          FlowFrame flow, const CenterState& state,
                                          StrokeReport* report) const {
  const bool translation = flow.motion.translationOnly();
  FlowResult result = flowFrame(flow, stroke.brush, p.affinity, settings_.binding);
  FrameDelta delta = resultDelta(g, result, translation, state);
  if (flow.anchor && translation && !delta.rotationsAfter.empty()) {
    // Dual-quaternion blending turns the skin beyond the centers further than the linear
    // blend the gain assumes: the drag is rescaled once by how far the anchor really got.
    const Eigen::Vector3f t = flow.motion.translation;
    const float along = anchorShift(delta, state, *flow.anchor).dot(t);
    if (along > 0) {
      flow.motion.translation = t * (t.squaredNorm() / along);
      result = flowFrame(flow, stroke.brush, p.affinity, settings_.binding);
      delta = resultDelta(g, result, translation, state);
    }
  }
  if (report) *report = result.report;
  if (!stroke.brush.noFold || !foldsSurface(delta, state)) return delta;
  // The largest share of the motion (by bisection) whose surface turns no triangle over.
  const float window = flow.window;
  float kept = 0;
  FrameDelta best;
  best.frame = g;
  float lo = 0, hi = 1;
  for (int step = 0; step < 6; ++step) {
    const float mid = 0.5f * (lo + hi);
    flow.window = window * mid;
    FrameDelta trial = resultDelta(g, flowFrame(flow, stroke.brush, p.affinity, settings_.binding),
                                   translation, state);
    if (foldsSurface(trial, state)) {
      hi = mid;
    } else {
      lo = kept = mid;
      best = std::move(trial);
    }
  }
  if (report) {
    report->foldsAvoided = true;
    report->kept = kept;
    report->follow *= kept;
  }
  return best;
}

Eigen::Vector3f EditSession::Impl::anchorShift(const FrameDelta& delta, const CenterState& state,
                                               const Eigen::Vector3f& anchor) const {
  const Points& c0 = *original_.frames[delta.frame].centers;
  const AnchorBinding bound = bindAnchor(state.positions(c0), anchor, settings_.binding);
  std::vector<DualQuaternion> motions;
  for (int32_t c : bound.centers) {
    // Center c's motion by the delta: from where it was (turned as it was) to where it goes.
    const auto it = std::lower_bound(delta.centers.begin(), delta.centers.end(), c);
    if (it == delta.centers.end() || *it != c) {
      motions.push_back(DualQuaternion::identity());
      continue;
    }
    const size_t i = it - delta.centers.begin();
    const Eigen::Vector3f from = (c0.row(c) + delta.offsetsBefore.row(i)).transpose();
    const Eigen::Vector3f to = (c0.row(c) + delta.offsetsAfter.row(i)).transpose();
    const Eigen::Quaternionf turn =
        (delta.rotationsAfter[i] * delta.rotationsBefore[i].conjugate()).normalized();
    motions.push_back(DualQuaternion::fromRigid(turn, to - turn * from));
  }
  return blend(motions, bound.weights).apply(anchor) - anchor;
}

bool EditSession::Impl::foldsSurface(const FrameDelta& delta, const CenterState& state) const {
  if (delta.centers.empty()) return false;
  CenterState after = state;
  applyCenters(delta, true, after);
  const Points before = vertices(delta.frame);
  Points moved = before;
  std::vector<char> touched(before.rows(), 0);
  deformTouched(delta, after, [&](int32_t v, const Eigen::Vector3f& position) {
    moved.row(v) = position.transpose();
    touched[v] = 1;
  });
  return anyTurned(before, moved, original_.frames[delta.frame].triangles, touched);
}

FrameDelta EditSession::Impl::resultDelta(int g, const FlowResult& result, bool translation,
                                          const CenterState& state) const {
  FrameDelta delta;
  delta.frame = g;
  const Points& c0 = *original_.frames[g].centers;
  std::vector<Eigen::RowVector3f> after, shifts;
  for (int j = 0; j < centerCount(); ++j) {
    if (!result.touched[j]) continue;
    const Eigen::RowVector3f offset = result.positions.row(j) - c0.row(j);
    const Eigen::Quaternionf& rotation = result.rotations[j];
    if (sameBits(offset, state.offsets.row(j)) && sameBits(rotation, state.rotations[j])) continue;
    delta.centers.push_back(j);
    after.push_back(offset);
    shifts.push_back(offset - state.offsets.row(j));
    if (!translation) {
      delta.rotationsBefore.push_back(state.rotations[j]);
      delta.rotationsAfter.push_back(rotation);
    }
  }
  delta.offsetsAfter.resize(delta.centers.size(), 3);
  delta.offsetsBefore.resize(delta.centers.size(), 3);
  for (size_t i = 0; i < delta.centers.size(); ++i) {
    delta.offsetsAfter.row(i) = after[i];
    delta.offsetsBefore.row(i) = state.offsets.row(delta.centers[i]);
  }
  if (translation && settings_.blending == Blending::DualQuaternion && !delta.centers.empty())
    estimateRotations(g, state.positions(c0), shifts, state, delta);
  return delta;
}

}  // namespace tvm
