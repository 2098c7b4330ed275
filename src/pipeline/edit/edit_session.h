#pragma once
// EditSession: the one owner of editing state, driven the same way by the GUI, the command
// line and the tests. It keeps the original sequence (read-only), the current center state
// of every frame, a surface binding per frame (built lazily against the ORIGINAL centers,
// block by block where edits reach, in parallel, cached — or, for a frame nothing laid out
// yet, found again by each edit, frame_binding.h), the current vertices (kept only where
// edits wrote, edited_vertices.h), the undo history and the edit log.
//
// Vertices are a function of the original frame and the center state (surface_deformer.h),
// so a commit recomputes only the vertices bound to centers it moved, and undo restores the
// previous centers and vertices bit for bit. One call at a time: the session is not meant
// to be used from two threads at once (run commit on a worker and wait for it).
#include <cstddef>
#include <filesystem>
#include <memory>
#include <mutex>
#include <span>
#include <vector>

#include "pipeline/edit/affinity.h"
#include "pipeline/edit/center_state.h"
#include "pipeline/edit/edit_history.h"
#include "pipeline/edit/edited_vertices.h"
#include "pipeline/edit/frame_binding.h"
#include "pipeline/edit/operation.h"
#include "pipeline/edit/surface_binding.h"
#include "pipeline/edit/surface_deformer.h"
#include "pipeline/model/progress.h"
#include "pipeline/model/sequence.h"

namespace tvm {

// Wall-clock seconds of the last commit by stage, the figures the published editor reported:
// carrying the edit to every frame (neighbourhood Kabsch), spreading it over the centers of
// each frame (brush), and deforming the surfaces (binding the vertices it moves on the way:
// in frames without a cached binding the two are one pass).
struct CommitTimings {
  double carry = 0, spread = 0, surface = 0;
  double total() const { return carry + spread + surface; }
};

struct SessionSettings {
  BindingSettings binding;
  Blending blending = Blending::Linear;
  AffinitySettings affinity;
  size_t historyBytes = size_t{256} << 20;  // undo memory cap; oldest steps dropped beyond
};

class EditSession {
 public:
  // Throws Error when the sequence has no centers or is invalid.
  explicit EditSession(Sequence original, SessionSettings settings = {});
  ~EditSession();
  EditSession(const EditSession&) = delete;
  EditSession& operator=(const EditSession&) = delete;

  const Sequence& original() const { return original_; }
  const SessionSettings& settings() const { return settings_; }
  int frameCount() const { return original_.frameCount(); }
  int centerCount() const { return original_.centersPerFrame(); }

  // Current state of a frame: its vertices (a copy: edited frames are stored sparsely).
  Points vertices(int frame) const;
  bool edited(int frame) const { return !edited_[frame].empty(); }
  Points centers(int frame) const;
  const CenterState& centerState(int frame) const { return state_[frame]; }
  Eigen::Vector3f center(int frame, int center) const;

  // The frame's binding with every block bound (built on first use). Edits bind only the
  // blocks they reach, so this is for warming up a frame and for inspection.
  const FrameBinding& binding(int frame) const;
  // Builds every missing binding in parallel; cancellable (built ones stay cached).
  void bindAll(const Progress& progress = {}) const;
  // Whether the frame's binding is laid out (by bindAll or binding); an edit scans the
  // frames that are not, keeping nothing. Not while bindAll runs on another thread.
  bool laidOut(int frame) const { return bindings_[frame] && bindings_[frame]->laidOut(); }
  // Trajectory affinity of every center to `effector` (computed once, cached).
  std::span<const float> affinity(int effector) const;
  const TrajectoryAffinity& trajectoryAffinity() const { return *affinity_; }

  // One frame's vertices as they would be after `stroke`, without changing any state (for
  // dragging). When `centers` is given it receives the frame's centers as the stroke would
  // place them. Throws Error when the stroke does not fit the sequence.
  Points preview(int frame, const Stroke& stroke, Points* centers = nullptr) const;
  // Applies `stroke` to every frame as one undo step and appends it to the log. A cancel
  // (Cancelled thrown) leaves the state as it was. Throws Error when the stroke does not fit.
  void commit(const Stroke& stroke, const Progress& progress = {});
  // Stage timings of the last successful commit (zeros before the first).
  const CommitTimings& lastCommitTimings() const { return lastTimings_; }

  bool canUndo() const { return history_.canUndo(); }
  bool canRedo() const { return history_.canRedo(); }
  void undo();  // no-op when !canUndo()
  void redo();  // no-op when !canRedo()
  std::vector<HistoryEntry> history() const { return history_.entries(); }

  // The strokes that made the current state, in order (undone ones excluded). Replaying
  // them on a fresh session with the same settings gives bit-identical vertices.
  const std::vector<Stroke>& log() const { return log_; }

  // The current frames as a sequence (original layout and file names).
  Sequence currentSequence() const;
  // Writes the current frames to the new folder `target` (never over `inputFolder`) and the
  // edit log as target/edits.json. Returns the written folder.
  std::filesystem::path save(const std::filesystem::path& target,
                             const std::filesystem::path& inputFolder,
                             const Progress& progress = {}) const;

  // Bytes held by the session's own state (current vertices, center states, bindings,
  // history), not counting the original sequence.
  size_t memoryBytes() const;

 private:
  struct Prepared;
  Prepared prepare(const Stroke& stroke) const;
  FrameDelta strokeFrame(int frame, const Stroke& stroke, const Prepared& prepared) const;
  // Translation strokes under dual-quaternion blending: each moved center's rotation from
  // its neighbourhood's motion (`before`: the frame's center positions before the stroke,
  // `shifts`: what the stroke moved each of delta.centers by).
  void estimateRotations(int frame, const Points& before,
                         std::span<const Eigen::RowVector3f> shifts, FrameDelta& delta) const;
  FrameDelta rigidPerCenterFrame(int frame, const Stroke& stroke, const Prepared& prepared) const;
  void validate(const Stroke& stroke) const;
  // The frame's binding with only the blocks bound that edits needed so far.
  const FrameBinding& frameBinding(int frame) const;
  std::vector<char> movedFlags(const FrameDelta& delta) const;
  // Sets the delta's before or after values in `state`.
  void applyCenters(const FrameDelta& delta, bool after, CenterState& state) const;
  // Recomputes the vertices bound to the centers `delta` moved from `state` (the state after
  // the delta), handing each to `write(vertex, position)`. Defined and used in the .cpp only.
  template <class Write>
  void deformTouched(const FrameDelta& delta, const CenterState& state, Write&& write) const;
  // Applies every frame of an undo step, to its before (undo) or after (redo) values.
  void applyStep(const EditStep& step, bool after);

  Sequence original_;
  SessionSettings settings_;
  std::vector<CenterState> state_;
  std::vector<EditedVertices> edited_;  // empty: the frame is unchanged, its original is current
  mutable std::vector<std::unique_ptr<FrameBinding>> bindings_;
  std::unique_ptr<std::once_flag[]> bindingOnce_;
  std::unique_ptr<TrajectoryAffinity> affinity_;
  EditHistory history_;
  std::vector<Stroke> log_, redoLog_;
  CommitTimings lastTimings_;
};

}  // namespace tvm
