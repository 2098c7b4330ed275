#pragma once
// EditSession: the editing engine. It keeps the original sequence (read-only), the current
// center state of every frame, a surface binding per frame (built lazily against the
// ORIGINAL centers, block by block where edits reach, in parallel, cached — or, for a frame
// nothing laid out yet, found again by each edit, frame_binding.h) and the current vertices
// (kept only where edits wrote, edited_vertices.h). What the user adds around it — the paint
// mask, the one undo history, the edit log, dirty state — is the EditDocument's
// (edit_document.h); the session only applies steps and hands each commit's step back.
//
// Vertices are a function of the original frame and the center state (surface_deformer.h),
// so a commit recomputes only the vertices bound to centers it moved, and applying a step's
// before values restores the previous centers and vertices bit for bit.
//
// Threads: calls that change state (commit, apply) run one at a time, and no other call
// overlaps them except these, which are safe from any thread at any time: bindAll (the
// GUI's background binding), binding, affinity and trajectoryAffinity (cached, thread-safe),
// settings, original, frameCount and centerCount. Everything else reads the current state
// and must not overlap a commit or apply.
#include <filesystem>
#include <memory>
#include <span>

#include "pipeline/edit/center_state.h"
#include "pipeline/edit/edit_step.h"
#include "pipeline/edit/operation.h"
#include "pipeline/edit/session_settings.h"
#include "pipeline/model/progress.h"
#include "pipeline/model/sequence.h"

namespace tvm {

class FrameBinding;
class TrajectoryAffinity;

// Wall-clock seconds of the last commit by stage, the figures the published editor reported:
// carrying the edit to every frame (neighbourhood Kabsch), spreading it over the centers of
// each frame (brush), and deforming the surfaces (binding the vertices it moves on the way:
// in frames without a cached binding the two are one pass).
struct CommitTimings {
  double carry = 0, spread = 0, surface = 0;
  double total() const { return carry + spread + surface; }
};

class EditSession {
 public:
  // Throws Error when the sequence has no centers or is invalid.
  explicit EditSession(Sequence original, SessionSettings settings = {});
  ~EditSession();
  EditSession(const EditSession&) = delete;
  EditSession& operator=(const EditSession&) = delete;

  const Sequence& original() const;
  const SessionSettings& settings() const;
  int frameCount() const;
  int centerCount() const;

  // Current state of a frame: its vertices (a copy: edited frames are stored sparsely).
  Points vertices(int frame) const;
  bool edited(int frame) const;
  Points centers(int frame) const;
  const CenterState& centerState(int frame) const;
  Eigen::Vector3f center(int frame, int center) const;

  // The frame's binding with every block bound (built on first use). Edits bind only the
  // blocks they reach, so this is for warming up a frame and for inspection.
  const FrameBinding& binding(int frame) const;
  // Builds every missing binding in parallel; cancellable (built ones stay cached).
  void bindAll(const Progress& progress = {}) const;
  // Whether the frame's binding is laid out (by bindAll or binding); an edit scans the
  // frames that are not, keeping nothing. Not while bindAll runs on another thread.
  bool laidOut(int frame) const;
  // Trajectory affinity of every center to `effector` (computed once, cached).
  std::span<const float> affinity(int effector) const;
  const TrajectoryAffinity& trajectoryAffinity() const;

  // One frame's vertices as they would be after `stroke`, without changing any state (for
  // dragging). When `centers` is given it receives the frame's centers as the stroke would
  // place them, and `report` what the stroke did in its own frame (the flow steps the no-fold
  // rule took, how far an anchored surface point follows). Throws Error when the stroke does
  // not fit the sequence.
  Points preview(int frame, const Stroke& stroke, Points* centers = nullptr,
                 StrokeReport* report = nullptr) const;
  // Applies `stroke` to every frame and returns what it changed (apply(step, false) undoes
  // it; step.report as preview's). A cancel (Cancelled thrown) leaves the state as it was. Throws
  // Error when the stroke does not fit.
  EditStep commit(const Stroke& stroke, const Progress& progress = {});
  // Sets every frame of `step` to its after (redo) or before (undo) values; the state must
  // be the step's other side (the document's history keeps that order).
  void apply(const EditStep& step, bool after);
  // Stage timings of the last successful commit (zeros before the first).
  const CommitTimings& lastCommitTimings() const;

  // The current frames as a sequence (original layout and file names, the files' surface
  // attributes; edited frames with their moved vertices' normals recomputed).
  Sequence currentSequence() const;

  // Bytes held by the session's own state (current vertices, center states, bindings), not
  // counting the original sequence.
  size_t memoryBytes() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tvm
