#pragma once
// Inside the edit session (edit_session.cpp and the files that hold its stroke kinds: guided
// strokes in edit_session_guided.cpp, rigid per-center motions and rotation estimates in
// edit_session_rigid.cpp): its state, what a stroke needs in every frame, and the steps of a
// commit. Not part of the pipeline's API.
#include "pipeline/edit/edit_session.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <limits>
#include <memory>
#include <mutex>
#include <string>

#include "pipeline/edit/affinity.h"
#include "pipeline/edit/bone_tool.h"
#include "pipeline/edit/carry.h"
#include "pipeline/edit/edited_vertices.h"
#include "pipeline/edit/fold_guard.h"
#include "pipeline/edit/frame_binding.h"
#include "pipeline/edit/mirror_stroke.h"
#include "pipeline/edit/neighbourhood_rotation.h"
#include "pipeline/edit/stroke_flow.h"
#include "pipeline/edit/surface_anchor.h"
#include "pipeline/model/error.h"
#include "pipeline/model/moved_normals.h"

namespace tvm::edit_session_detail {

inline bool sameBits(const Eigen::RowVector3f& a, const Eigen::RowVector3f& b) {
  return (a.array() == b.array()).all() && std::signbit(a.x()) == std::signbit(b.x()) &&
         std::signbit(a.y()) == std::signbit(b.y()) && std::signbit(a.z()) == std::signbit(b.z());
}

inline bool sameBits(const Eigen::Quaternionf& a, const Eigen::Quaternionf& b) {
  return a.coeffs() == b.coeffs();
}

inline DualQuaternion conjugated(const DualQuaternion& q, const RigidTransform& a) {
  const RigidTransform m = q.toRigid();
  RigidTransform r;
  r.rotation = a.rotation * m.rotation * a.rotation.transpose();
  r.translation = a.rotation * m.translation + a.translation - r.rotation * a.translation;
  return DualQuaternion::fromRigid(r);
}

inline bool isIdentity(const DualQuaternion& q) {
  return q.dual.coeffs().isZero(0.0f) && std::abs(q.real.w()) == 1.0f && q.real.vec().isZero(0.0f);
}

}  // namespace tvm::edit_session_detail

namespace tvm {

struct MirrorPart;

struct Prepared {
  int effector = 0;
  std::vector<int32_t> effectors;  // brush origins (centers), empty for a pivot point
  LocalMotion motion;              // in the edited frame
  std::vector<RigidTransform> carry;
  std::vector<float> affinity;
  std::vector<double> window;
  // RigidPerCenter: per listed center its motion, and per moving one its carry.
  std::vector<std::vector<RigidTransform>> perCenterCarry;
  std::vector<char> listed;
  std::vector<float> assignment;  // BoneRotate: each center's share of the turn
  std::shared_ptr<const MirrorPart> mirror;
};

// Symmetry: the mirrored stroke, prepared against the same state as the stroke itself.
struct MirrorPart {
  Stroke stroke;
  Prepared prepared;
};

// The session's state and the steps of a commit. Prepared is what a stroke needs in every
// frame, computed once per stroke.
struct EditSession::Impl {
  Impl(Sequence original, SessionSettings settings);

  int frameCount() const { return original_.frameCount(); }
  int centerCount() const { return original_.centersPerFrame(); }
  Points vertices(int frame) const;
  Points centers(int frame) const;
  Eigen::Vector3f center(int frame, int center) const;
  const FrameBinding& binding(int frame) const;
  void bindAll(const Progress& progress) const;
  std::span<const float> affinity(int effector) const;
  Points preview(int frame, const Stroke& stroke, Points* centers, StrokeReport* report) const;
  EditStep commit(const Stroke& stroke, const Progress& progress);
  void apply(const EditStep& step, bool after);
  Sequence currentSequence() const;
  size_t memoryBytes() const;

  Prepared prepare(const Stroke& stroke) const;
  // The frame's change: the stroke, then its mirror (when it has one) on top.
  FrameDelta strokeFrame(int frame, const Stroke& stroke, const Prepared& prepared,
                         StrokeReport* report) const;
  FrameDelta singleFrame(int frame, const Stroke& stroke, const Prepared& prepared,
                         const CenterState& state, StrokeReport* report) const;
  // A flowed or anchored stroke's frame; with the no-fold rule the largest share of its
  // motion that turns no triangle of the frame's surface over.
  FrameDelta guidedDelta(int frame, const Stroke& stroke, const Prepared& prepared, FlowFrame flow,
                         const CenterState& state, StrokeReport* report) const;
  // How far a surface point moves with `delta` under dual-quaternion blending.
  Eigen::Vector3f anchorShift(const FrameDelta& delta, const CenterState& state,
                              const Eigen::Vector3f& anchor) const;
  // Whether the frame's surface turns a non-degenerate triangle over with `delta` applied.
  bool foldsSurface(const FrameDelta& delta, const CenterState& state) const;
  // A flowed or anchored stroke's or a bone's frame as a delta from `state`.
  FrameDelta resultDelta(int frame, const FlowResult& result, bool translation,
                         const CenterState& state) const;
  // Translation strokes under dual-quaternion blending: each moved center's rotation from
  // its neighbourhood's motion (`before`: the frame's center positions before the stroke,
  // `shifts`: what the stroke moved each of delta.centers by).
  void estimateRotations(int frame, const Points& before,
                         std::span<const Eigen::RowVector3f> shifts, const CenterState& state,
                         FrameDelta& delta) const;
  FrameDelta rigidPerCenterFrame(int frame, const Stroke& stroke, const Prepared& prepared,
                                 const CenterState& state) const;
  void validate(const Stroke& stroke) const;
  // The frame's binding with only the blocks bound that edits needed so far.
  const FrameBinding& frameBinding(int frame) const;
  std::vector<char> movedFlags(const FrameDelta& delta) const;
  // Sets the delta's before or after values in `state`.
  void applyCenters(const FrameDelta& delta, bool after, CenterState& state) const;
  // Recomputes the vertices bound to the centers `delta` moved from `state` (the state after
  // the delta), handing each to `write(vertex, position)`.
  template <class Write>
  void deformTouched(const FrameDelta& delta, const CenterState& state, Write&& write) const;

  Sequence original_;
  SessionSettings settings_;
  std::vector<CenterState> state_;
  std::vector<EditedVertices> edited_;  // empty: the frame is unchanged, its original is current
  mutable std::vector<std::unique_ptr<FrameBinding>> bindings_;
  std::unique_ptr<std::once_flag[]> bindingOnce_;
  std::unique_ptr<TrajectoryAffinity> affinity_;
  CommitTimings lastTimings_;
};

template <class Write>
void EditSession::Impl::deformTouched(const FrameDelta& delta, const CenterState& state,
                                      Write&& write) const {
  if (delta.centers.empty()) return;
  std::vector<DualQuaternion> motions;
  if (settings_.blending == Blending::DualQuaternion) {
    bool anyRotation = false;
    for (int c = 0; c < state.size() && !anyRotation; ++c)
      anyRotation = state.rotated(c);
    if (anyRotation) motions = centerMotions(*original_.frames[delta.frame].centers, state);
  }
  const Blending blending = motions.empty() ? Blending::Linear : settings_.blending;
  // Only vertices bound to a moved center change; all others keep their bits.
  const Points& v0 = original_.frames[delta.frame].vertices;
  frameBinding(delta.frame)
      .forEachTouched(
          movedFlags(delta), delta.centers,
          [&](int32_t v, std::span<const int32_t> centers, std::span<const float> weights) {
            write(v,
                  deformVertex(v0.row(v).transpose(), centers, weights, state, motions, blending));
          });
}

}  // namespace tvm
