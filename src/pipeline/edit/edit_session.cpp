#include "pipeline/edit/edit_session.h"

#include "pipeline/edit/edit_session_internals.h"

namespace tvm {

using edit_session_detail::conjugated;
using edit_session_detail::isIdentity;
using edit_session_detail::sameBits;

EditSession::Impl::Impl(Sequence original, SessionSettings settings)
    : original_(std::move(original)), settings_(settings) {
  original_.validate();
  if (!original_.hasCenters())
    throw Error("sequence '" + original_.name + "' has no centers: track it before editing");
  const int nf = frameCount();
  state_.assign(nf, CenterState::identity(centerCount()));
  edited_.resize(nf);
  bindings_.resize(nf);
  bindingOnce_ = std::make_unique<std::once_flag[]>(nf);
  std::vector<const Points*> frames;
  for (const Frame& f : original_.frames)
    frames.push_back(&*f.centers);
  affinity_ = std::make_unique<TrajectoryAffinity>(std::move(frames), settings_.affinity);
}

Points EditSession::Impl::vertices(int frame) const {
  const Points& original = original_.frames[frame].vertices;
  return edited_[frame].empty() ? original : edited_[frame].current(original);
}

Points EditSession::Impl::centers(int frame) const {
  return state_[frame].positions(*original_.frames[frame].centers);
}

Eigen::Vector3f EditSession::Impl::center(int frame, int c) const {
  return (original_.frames[frame].centers->row(c) + state_[frame].offsets.row(c)).transpose();
}

const FrameBinding& EditSession::Impl::frameBinding(int frame) const {
  std::call_once(bindingOnce_[frame], [&] {
    const Frame& f = original_.frames[frame];
    // Isolated: while waiting for its parallel parts this thread must not pick up another
    // task that needs this frame's binding (it would wait for itself).
    tbb::this_task_arena::isolate([&] {
      bindings_[frame] = std::make_unique<FrameBinding>(f.vertices, *f.centers, settings_.binding);
    });
  });
  return *bindings_[frame];
}

const FrameBinding& EditSession::Impl::binding(int frame) const {
  const FrameBinding& b = frameBinding(frame);
  tbb::this_task_arena::isolate([&] { b.bindAll(); });
  return b;
}

void EditSession::Impl::bindAll(const Progress& progress) const {
  const int nf = frameCount();
  const int chunk = 16;
  for (int start = 0; start < nf; start += chunk) {
    report(progress, static_cast<double>(start) / nf, "binding surfaces");
    tbb::parallel_for(start, std::min(nf, start + chunk), [&](int f) { binding(f); });
  }
  report(progress, 1.0, "binding surfaces");
}

std::span<const float> EditSession::Impl::affinity(int effector) const {
  return affinity_->row(effector);
}

void EditSession::Impl::validate(const Stroke& stroke) const {
  const int k = centerCount();
  if (stroke.frame < 0 || stroke.frame >= frameCount())
    throw Error("edit frame " + std::to_string(stroke.frame) + " out of range (0.." +
                std::to_string(frameCount() - 1) + ")");
  auto checkCenter = [&](int c) {
    if (c < 0 || c >= k)
      throw Error("center " + std::to_string(c) + " out of range (0.." + std::to_string(k - 1) +
                  ")");
  };
  validateBrush(stroke.brush, k);
  if (stroke.carry.neighbors < 1) throw Error("carry needs at least 1 Kabsch neighbour");
  std::visit(
      [&](const auto& op) {
        using T = std::decay_t<decltype(op)>;
        if constexpr (std::is_same_v<T, TranslateCenter>) {
          checkCenter(op.center);
          if (!op.translation.allFinite()) throw Error("translation must be finite");
        } else if constexpr (std::is_same_v<T, TranslateCenters>) {
          if (op.centers.empty()) throw Error("translate needs at least one selected center");
          for (int c : op.centers)
            checkCenter(c);
          if (!op.translation.allFinite()) throw Error("translation must be finite");
        } else if constexpr (std::is_same_v<T, RotateAbout>) {
          if (op.pivotCenter >= 0) checkCenter(op.pivotCenter);
          if (!(op.axis.norm() > 0) || !op.axis.allFinite() || !std::isfinite(op.angle))
            throw Error("rotation needs a non-zero finite axis and a finite angle");
        } else if constexpr (std::is_same_v<T, ScaleAbout>) {
          checkCenter(op.center);
          if (!(op.factor > 0) || !std::isfinite(op.factor))
            throw Error("scale factor must be positive and finite");
        } else if constexpr (std::is_same_v<T, RigidEffector>) {
          checkCenter(op.center);
          if (!op.translation.allFinite() || !op.rotation.coeffs().allFinite() ||
              !(op.rotation.norm() > 0))
            throw Error("rigid move needs a finite translation and a non-zero finite rotation");
        } else if constexpr (std::is_same_v<T, BoneRotate>) {
          for (int c : op.centers)
            checkCenter(c);
          if (op.farCenter >= 0) checkCenter(op.farCenter);
          if (!op.from.allFinite() || !op.to.allFinite() || !((op.to - op.from).norm() > 0) ||
              !std::isfinite(op.angle))
            throw Error("the bone needs two distinct finite axis points and a finite angle");
        } else {
          if (op.centers.size() != op.motions.size())
            throw Error("rigid edit lists " + std::to_string(op.centers.size()) + " centers but " +
                        std::to_string(op.motions.size()) + " motions");
          if (op.centers.empty()) throw Error("rigid edit lists no centers");
          for (int c : op.centers)
            checkCenter(c);
        }
      },
      stroke.operation);
  validateAmount(stroke.carry.amount);
  if (stroke.anchor && !stroke.anchor->allFinite()) throw Error("the anchor must be finite");
  if (stroke.mirror) validMirrorPlane(stroke.mirror->normal, stroke.mirror->offset);
}

Prepared EditSession::Impl::prepare(const Stroke& stroke) const {
  validate(stroke);
  Prepared p;
  const int f = stroke.frame;
  const int k = centerCount();
  const CenterPositions positions = [this](int frame, int c) { return center(frame, c); };
  std::visit(
      [&](const auto& op) {
        using T = std::decay_t<decltype(op)>;
        if constexpr (std::is_same_v<T, TranslateCenter>) {
          p.effector = op.center;
          p.effectors = {op.center};
          p.motion.translation = op.translation;
        } else if constexpr (std::is_same_v<T, TranslateCenters>) {
          p.effector = op.centers.front();
          p.effectors = op.centers;
          p.motion.translation = op.translation;
        } else if constexpr (std::is_same_v<T, RotateAbout>) {
          p.motion.rotation = Eigen::Quaternionf(Eigen::AngleAxisf(op.angle, op.axis.normalized()));
          if (op.pivotCenter >= 0) {
            p.effector = op.pivotCenter;
            p.effectors = {op.pivotCenter};
            p.motion.pivot = center(f, op.pivotCenter);
          } else {
            // The carry follows the center nearest the pivot point.
            float best = std::numeric_limits<float>::infinity();
            for (int c = 0; c < k; ++c) {
              const float d = (center(f, c) - op.pivotPoint).squaredNorm();
              if (d < best) best = d, p.effector = c;
            }
            p.motion.pivot = op.pivotPoint;
          }
        } else if constexpr (std::is_same_v<T, ScaleAbout>) {
          p.effector = op.center;
          p.effectors = {op.center};
          p.motion.pivot = center(f, op.center);
          p.motion.scale = op.factor;
        } else if constexpr (std::is_same_v<T, RigidEffector>) {
          p.effector = op.center;
          p.effectors = {op.center};
          p.motion.pivot = center(f, op.center);
          p.motion.rotation = op.rotation.normalized();
          p.motion.translation = op.translation;
        } else if constexpr (std::is_same_v<T, BoneRotate>) {
          p.assignment = boneAssignment(op, stroke.brush, positions, frameCount(), k,
                                        op.farCenter >= 0 ? affinity_->spacing() : 1.0);
          p.effector = boneEffector(p.assignment, centers(f), op.from);
        } else {
          p.effector = op.centers.front();
        }
      },
      stroke.operation);

  const int nf = frameCount();
  p.window.resize(nf);
  for (int g = 0; g < nf; ++g)
    p.window[g] = stroke.carry.window.weight(g, f) * stroke.carry.amount.at(g);
  const bool needAffinity = stroke.brush.affinityAware || stroke.carry.method == CarryMethod::Rigid;
  auto affinityOf = [&](int e) {
    return needAffinity ? affinity_->row(e) : std::span<const float>();
  };
  if (needAffinity) {
    const auto row = affinity_->row(p.effector);
    p.affinity.assign(row.begin(), row.end());
  }
  if (const auto* rigid = std::get_if<RigidPerCenter>(&stroke.operation)) {
    p.listed.assign(k, 0);
    p.perCenterCarry.resize(rigid->centers.size());
    for (size_t i = 0; i < rigid->centers.size(); ++i) {
      p.listed[rigid->centers[i]] = 1;
      if (isIdentity(rigid->motions[i])) continue;  // anchors stay put in every frame
      p.perCenterCarry[i] = carryTransforms(positions, nf, k, f, rigid->centers[i], stroke.carry,
                                            affinityOf(rigid->centers[i]));
    }
  } else if (std::holds_alternative<BoneRotate>(stroke.operation)) {
    p.carry = boneCarry(positions, nf, k, f, p.assignment);
  } else {
    p.carry = carryTransforms(
        positions, nf, k, f, p.effector, stroke.carry,
        needAffinity ? std::span<const float>(p.affinity) : std::span<const float>());
  }
  if (stroke.mirror) {
    auto part = std::make_shared<MirrorPart>();
    part->stroke = mirroredStroke(stroke, centers(f), *stroke.mirror);
    part->prepared = prepare(part->stroke);
    p.mirror = std::move(part);
  }
  return p;
}

FrameDelta EditSession::Impl::strokeFrame(int g, const Stroke& stroke, const Prepared& p,
                                          StrokeReport* report) const {
  const CenterState& state = state_[g];
  FrameDelta first = singleFrame(g, stroke, p, state, report);
  if (!p.mirror) return first;
  CenterState between = state;
  applyCenters(first, true, between);
  StrokeReport mirrored;
  const FrameDelta second =
      singleFrame(g, p.mirror->stroke, p.mirror->prepared, between, report ? &mirrored : nullptr);
  if (report) {
    report->flowSteps = std::max(report->flowSteps, mirrored.flowSteps);
    report->foldsAvoided = report->foldsAvoided || mirrored.foldsAvoided;
    report->follow = std::min(report->follow, mirrored.follow);
  }
  if (second.centers.empty()) return first;
  CenterState after = between;
  applyCenters(second, true, after);
  // One delta from the state before both to the state after both.
  FrameDelta merged;
  merged.frame = g;
  std::set_union(first.centers.begin(), first.centers.end(), second.centers.begin(),
                 second.centers.end(), std::back_inserter(merged.centers));
  const bool rotations = !first.rotationsAfter.empty() || !second.rotationsAfter.empty();
  merged.offsetsBefore.resize(merged.centers.size(), 3);
  merged.offsetsAfter.resize(merged.centers.size(), 3);
  for (size_t i = 0; i < merged.centers.size(); ++i) {
    const int32_t c = merged.centers[i];
    merged.offsetsBefore.row(i) = state.offsets.row(c);
    merged.offsetsAfter.row(i) = after.offsets.row(c);
    if (rotations) {
      merged.rotationsBefore.push_back(state.rotations[c]);
      merged.rotationsAfter.push_back(after.rotations[c]);
    }
  }
  return merged;
}

FrameDelta EditSession::Impl::singleFrame(int g, const Stroke& stroke, const Prepared& p,
                                          const CenterState& state, StrokeReport* report) const {
  if (std::holds_alternative<RigidPerCenter>(stroke.operation))
    return rigidPerCenterFrame(g, stroke, p, state);
  FrameDelta delta;
  delta.frame = g;
  const float window = static_cast<float>(p.window[g]);
  if (window == 0) return delta;
  const Points& c0 = *original_.frames[g].centers;
  const Points positions = state.positions(c0);
  if (const auto* bone = std::get_if<BoneRotate>(&stroke.operation))
    return resultDelta(
        g, boneFrame(positions, state.rotations, *bone, p.carry[g], p.assignment, window), false,
        state);
  std::vector<Eigen::RowVector3f> after;   // collected, then copied once
  std::vector<Eigen::RowVector3f> shifts;  // translation strokes: what each center moved by

  LocalMotion m = p.motion.conjugated(p.carry[g]);
  std::vector<Eigen::Vector3f> origins;
  for (int32_t e : p.effectors)
    origins.push_back(positions.row(e).transpose());
  if (const auto* rotate = std::get_if<RotateAbout>(&stroke.operation)) {
    if (rotate->pivotCenter < 0) origins.push_back(m.pivot);
  }
  if (!p.effectors.empty() && !std::holds_alternative<TranslateCenters>(stroke.operation))
    m.pivot = origins.front();  // a center pivot is where that center is in this frame
  if (stroke.anchor || stroke.brush.noFold) {
    FlowFrame flow;
    flow.positions = positions;
    flow.rotations = state.rotations;
    flow.motion = m;
    flow.effectors = p.effectors;
    flow.pivotIsEffector =
        !p.effectors.empty() && !std::holds_alternative<TranslateCenters>(stroke.operation);
    if (p.effectors.empty()) flow.fixedOrigin = m.pivot;
    if (stroke.anchor) flow.anchor = p.carry[g].rotation * *stroke.anchor + p.carry[g].translation;
    flow.window = window;
    return guidedDelta(g, stroke, p, flow, state, report);
  }

  std::vector<float> weights;
  spreadWeights(positions, origins, stroke.brush, p.affinity, weights);
  const bool translation = m.translationOnly();
  for (int j = 0; j < centerCount(); ++j) {
    const float w = weights[j] * window;
    if (w == 0) continue;
    Eigen::RowVector3f offset;
    Eigen::Quaternionf rotation = state.rotations[j];
    Eigen::RowVector3f shift;
    if (translation) {
      shift = w * m.translation.transpose();
      offset = state.offsets.row(j) + shift;
    } else {
      Eigen::Quaternionf turn;
      const Eigen::Vector3f moved = m.partial(w, positions.row(j).transpose(), turn);
      offset = moved.transpose() - c0.row(j);
      rotation = (turn * rotation).normalized();
    }
    if (sameBits(offset, state.offsets.row(j)) && sameBits(rotation, state.rotations[j])) continue;
    delta.centers.push_back(j);
    after.push_back(offset);
    if (translation) shifts.push_back(shift);
    if (!translation) delta.rotationsAfter.push_back(rotation);
  }
  delta.offsetsAfter.resize(delta.centers.size(), 3);
  delta.offsetsBefore.resize(delta.centers.size(), 3);
  for (size_t i = 0; i < delta.centers.size(); ++i) {
    delta.offsetsAfter.row(i) = after[i];
    delta.offsetsBefore.row(i) = state.offsets.row(delta.centers[i]);
    if (!translation) delta.rotationsBefore.push_back(state.rotations[delta.centers[i]]);
  }
  if (translation && settings_.blending == Blending::DualQuaternion && !delta.centers.empty())
    estimateRotations(g, positions, shifts, state, delta);
  return delta;
}

std::vector<char> EditSession::Impl::movedFlags(const FrameDelta& delta) const {
  std::vector<char> moved(centerCount(), 0);
  for (int32_t c : delta.centers)
    moved[c] = 1;
  return moved;
}

void EditSession::Impl::applyCenters(const FrameDelta& delta, bool after,
                                     CenterState& state) const {
  const Points& offsets = after ? delta.offsetsAfter : delta.offsetsBefore;
  const auto& rotations = after ? delta.rotationsAfter : delta.rotationsBefore;
  for (size_t i = 0; i < delta.centers.size(); ++i) {
    state.offsets.row(delta.centers[i]) = offsets.row(i);
    if (!rotations.empty()) state.rotations[delta.centers[i]] = rotations[i];
  }
}

Points EditSession::Impl::preview(int frame, const Stroke& stroke, Points* centers,
                                  StrokeReport* report) const {
  if (frame < 0 || frame >= frameCount())
    throw Error("preview frame " + std::to_string(frame) + " out of range");
  const Prepared p = prepare(stroke);
  const FrameDelta delta = strokeFrame(frame, stroke, p, report);
  CenterState state = state_[frame];
  applyCenters(delta, true, state);
  Points out = vertices(frame);
  deformTouched(delta, state,
                [&](int32_t v, const Eigen::Vector3f& p) { out.row(v) = p.transpose(); });
  if (centers) *centers = state.positions(*original_.frames[frame].centers);
  return out;
}

EditStep EditSession::Impl::commit(const Stroke& stroke, const Progress& progress) {
  using Clock = std::chrono::steady_clock;
  auto seconds = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  };
  CommitTimings t;
  report(progress, 0.0, "carrying the edit");
  const auto t0 = Clock::now();
  const Prepared p = prepare(stroke);
  const auto t1 = Clock::now();
  t.carry = seconds(t0, t1);
  const int nf = frameCount();
  EditStep step;
  std::vector<FrameDelta> deltas(nf);
  // Compute every frame's change (and its binding) without touching the state, in chunks so
  // progress and cancel are seen on this thread between them.
  const int chunk = 32;
  for (int start = 0; start < nf; start += chunk) {
    report(progress, 0.5 * start / nf, "spreading over the centers");
    tbb::parallel_for(start, std::min(nf, start + chunk), [&](int g) {
      deltas[g] = strokeFrame(g, stroke, p, g == stroke.frame ? &step.report : nullptr);
    });
  }
  const auto t2 = Clock::now();
  t.spread = seconds(t1, t2);
  // Each frame's centers moved and its new vertices staged (binding what they need); the
  // vertices become current only below. A cancel or failure here moves the centers back,
  // so the state is as it was.
  std::vector<EditedVertices::Staged> staged(nf);
  std::vector<char> applied(nf, 0);
  try {
    for (int start = 0; start < nf; start += chunk) {
      report(progress, 0.5 + 0.45 * start / nf, "deforming surfaces");
      tbb::parallel_for(start, std::min(nf, start + chunk), [&](int g) {
        if (deltas[g].centers.empty()) return;
        applyCenters(deltas[g], true, state_[g]);
        applied[g] = 1;
        deformTouched(deltas[g], state_[g], [&](int32_t v, const Eigen::Vector3f& p) {
          EditedVertices::stage(staged[g], v, p);
        });
        edited_[g].prepare(staged[g]);
      });
    }
  } catch (...) {
    for (int g = 0; g < nf; ++g)
      if (applied[g]) applyCenters(deltas[g], false, state_[g]);
    throw;
  }
  const auto t3 = Clock::now();
  t.surface = seconds(t2, t3);
  // From here on nothing can fail or cancel: make the vertices current.
  tbb::parallel_for(0, nf, [&](int g) {
    if (!deltas[g].centers.empty()) edited_[g].install(staged[g]);
  });
  for (FrameDelta& d : deltas)
    if (!d.centers.empty()) step.frames.push_back(std::move(d));
  lastTimings_ = t;
  report(progress, 1.0, "done");
  return step;
}

void EditSession::Impl::apply(const EditStep& step, bool after) {
  tbb::parallel_for(0, static_cast<int>(step.frames.size()), [&](int i) {
    const FrameDelta& d = step.frames[i];
    applyCenters(d, after, state_[d.frame]);
    EditedVertices::Staged staged;
    deformTouched(d, state_[d.frame], [&](int32_t v, const Eigen::Vector3f& p) {
      EditedVertices::stage(staged, v, p);
    });
    edited_[d.frame].install(staged);
  });
}

Sequence EditSession::Impl::currentSequence() const {
  Sequence s = original_;
  for (int f = 0; f < frameCount(); ++f) {
    Frame& frame = s.frames[f];
    frame.vertices = vertices(f);
    frame.centers = centers(f);
    // The file's other attributes are carried as they are; moved vertices' normals follow
    // the moved surface (an unedited frame keeps its attributes exactly).
    if (!edited_[f].empty())
      frame.surface = withMovedNormals(frame.surface, original_.frames[f].vertices, frame.vertices,
                                       frame.triangles);
  }
  return s;
}

size_t EditSession::Impl::memoryBytes() const {
  size_t b = 0;
  for (int f = 0; f < frameCount(); ++f) {
    b += edited_[f].memoryBytes();
    b += state_[f].offsets.size() * sizeof(float) +
         state_[f].rotations.size() * sizeof(Eigen::Quaternionf);
    if (bindings_[f]) b += bindings_[f]->memoryBytes();
  }
  return b;
}

// The public face forwards to the state.

EditSession::EditSession(Sequence original, SessionSettings settings)
    : impl_(std::make_unique<Impl>(std::move(original), settings)) {}
EditSession::~EditSession() = default;

const Sequence& EditSession::original() const {
  return impl_->original_;
}
const SessionSettings& EditSession::settings() const {
  return impl_->settings_;
}
int EditSession::frameCount() const {
  return impl_->frameCount();
}
int EditSession::centerCount() const {
  return impl_->centerCount();
}
Points EditSession::vertices(int frame) const {
  return impl_->vertices(frame);
}
bool EditSession::edited(int frame) const {
  return !impl_->edited_[frame].empty();
}
Points EditSession::centers(int frame) const {
  return impl_->centers(frame);
}
const CenterState& EditSession::centerState(int frame) const {
  return impl_->state_[frame];
}
Eigen::Vector3f EditSession::center(int frame, int center) const {
  return impl_->center(frame, center);
}
const FrameBinding& EditSession::binding(int frame) const {
  return impl_->binding(frame);
}
void EditSession::bindAll(const Progress& progress) const {
  impl_->bindAll(progress);
}
bool EditSession::laidOut(int frame) const {
  return impl_->bindings_[frame] && impl_->bindings_[frame]->laidOut();
}
std::span<const float> EditSession::affinity(int effector) const {
  return impl_->affinity(effector);
}
const TrajectoryAffinity& EditSession::trajectoryAffinity() const {
  return *impl_->affinity_;
}
Points EditSession::preview(int frame, const Stroke& stroke, Points* centers,
                            StrokeReport* report) const {
  return impl_->preview(frame, stroke, centers, report);
}
EditStep EditSession::commit(const Stroke& stroke, const Progress& progress) {
  return impl_->commit(stroke, progress);
}
void EditSession::apply(const EditStep& step, bool after) {
  impl_->apply(step, after);
}
const CommitTimings& EditSession::lastCommitTimings() const {
  return impl_->lastTimings_;
}
Sequence EditSession::currentSequence() const {
  return impl_->currentSequence();
}
size_t EditSession::memoryBytes() const {
  return impl_->memoryBytes();
}

}  // namespace tvm
