#pragma once
// EditDocument: the one owner of editing state. Around the EditSession (frames, bindings,
// center states) it keeps what the user adds: the paint mask, ONE undo history of every step
// (edits and mask changes, in the user's order, each with its history row), the drag in
// progress with its preview, the log of the strokes that made the current frames, the edit
// log of the folder it was opened from, and whether it is saved. The desktop GUI, a pen, a
// VR controller, the command line and the tests drive it through the same calls.
//
// "Stroke" means one thing: an edit (operation + brush + carry, operation.h). A drag is a
// stroke in progress (beginDrag … commitDrag); a paint drag changes the mask the same way
// (beginPaintDrag … endPaintDrag) and becomes one mask step.
//
// Threads: one call at a time, except that while commit, commitDrag, replay or save runs on
// a worker the other thread may read session().affinity() and let session().bindAll() run
// (EditSession's contract); everything else waits for the worker.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/edit/edit_history.h"
#include "pipeline/edit/edit_log.h"
#include "pipeline/edit/edit_session.h"
#include "pipeline/edit/paint_mask.h"

namespace tvm {

struct HistoryRow {
  enum class State {
    Opened,   // an edit of the opened folder's own log: it made the frames opened
    Settled,  // applied, but dropped from undo by the memory cap
    Done,     // applied, can be undone
    Undone    // can be redone
  };
  std::string text;
  State state = State::Done;
};

class EditDocument {
 public:
  // `inputFolder` is where the sequence was read from (empty for one made in memory): saves
  // never go there, and its edits.json (when readable) is shown as the opened history.
  explicit EditDocument(std::unique_ptr<EditSession> session,
                        std::filesystem::path inputFolder = {});
  ~EditDocument();
  EditDocument(const EditDocument&) = delete;
  EditDocument& operator=(const EditDocument&) = delete;

  const EditSession& session() const { return *session_; }
  // Swaps in a session of the same sequence made with other settings (new surface
  // settings), keeping the mask, its steps and the selection. Only while nothing is edited
  // (!hasEdits()), so no step refers to the old session's state; throws Error otherwise or
  // when the new session has other centers.
  void replaceSession(std::unique_ptr<EditSession> session);
  const std::filesystem::path& inputFolder() const { return inputFolder_; }

  // The selected center: the move tool's effector, the rotate and scale tools' pivot (−1:
  // none). Not an undo step.
  int selected() const { return selected_; }
  void select(int center);
  // Why the input folder's edits.json could not be read (empty when it was, or is absent).
  const std::string& openedLogProblem() const { return openedLogProblem_; }

  // ---- The paint mask
  const PaintMask& mask() const { return mask_; }
  // Sets the mask without an undo step (the one kept for this folder from an earlier run).
  // Throws Error when it does not fit the centers.
  void restoreMask(PaintMask mask);
  // One mask step named `label` ("Clear weights", a click of the paint tool). False when it
  // changes nothing or a drag is open. Throws Error when the mask does not fit.
  bool changeMask(PaintMask mask, std::string label);
  // A paint drag: the mask changes live with every paintDrag and the whole drag becomes one
  // step (none when it ends where it began); cancelPaintDrag puts the mask back.
  void beginPaintDrag(std::string label);
  bool paintDrag(PaintMask mask);  // false when no paint drag is open
  void endPaintDrag();
  void cancelPaintDrag();
  bool isPainting() const { return paintDrag_.has_value(); }

  // ---- A stroke in progress: the mouse, a pen and a VR controller drive it the same way
  // A stroke of the tools: `operation` in `frame` with `brush` and `carry`, and the
  // document's mask.
  Stroke strokeOf(int frame, Operation operation, const Brush& brush,
                  const CarrySettings& carry) const;
  // The same anchored at `surfacePoint` (a point of `frame`'s surface, the front-most hit
  // under the cursor): the brush spreads from it and the point follows the edit, with the
  // no-fold rule on. A TranslateCenter, ScaleAbout or RigidEffector operation gets the center
  // nearest the point as the one that carries the edit to the other frames.
  Stroke anchoredStroke(int frame, const Eigen::Vector3f& surfacePoint, Operation operation,
                        const Brush& brush, const CarrySettings& carry) const;
  // Symmetry: strokeOf and anchoredStroke give every stroke this mirror (none: off). Not an
  // undo step; a mirrored stroke is one step with its mirror.
  void setMirror(std::optional<MirrorPlane> plane) { mirror_ = plane; }
  const std::optional<MirrorPlane>& mirror() const { return mirror_; }
  // Starts dragging `stroke` (usually from strokeOf); the preview is its frame as it is.
  // False when another drag or a paint drag is open. Throws Error when it does not fit.
  bool beginDrag(Stroke stroke);
  // The open drag with a new operation: the preview shows it. Throws Error when it does not
  // fit (the drag is then cancelled).
  void updateDrag(Operation operation);
  bool isDragging() const { return drag_.has_value(); }
  const Stroke& dragStroke() const { return drag_->stroke; }  // isDragging() must hold
  // The dragged frame as the open drag would leave it.
  const Points& previewVertices() const { return drag_->vertices; }
  const Points& previewCenters() const { return drag_->centers; }
  // What the previewed stroke does (the no-fold rule's steps, how far the anchor follows).
  const StrokeReport& previewReport() const { return drag_->report; }
  // Closes the drag and hands back the stroke to commit, or none when it moves nothing (a
  // click without a drag). The GUI commits it on a worker.
  std::optional<Stroke> endDrag();
  // endDrag, then commit: false, with nothing done, when the drag moves nothing.
  bool commitDrag(const Progress& progress = {});
  void cancelDrag();

  // ---- Commits
  // `stroke` as one step, with its own brush and mask (so a replay gives the same bytes).
  // A cancel leaves the state as it was. Throws Error when it does not fit.
  void commit(const Stroke& stroke, const Progress& progress = {});
  // The last commit's report (the status bar's "kept the surface from folding").
  const StrokeReport& lastReport() const { return lastReport_; }
  // Every stroke of `log`, one step each. What was committed before a cancel or an error
  // stays (then rethrown); `committed` counts it.
  void replay(const EditLog& log, const Progress& progress = {}, int* committed = nullptr);

  // ---- The one history
  // Not while a drag or a paint drag is open.
  bool canUndo() const;
  bool canRedo() const;
  void undo();  // no-op when !canUndo()
  void redo();  // no-op when !canRedo()
  // Undoes or redoes until `applied` rows are applied, as far as reachable (the opened and
  // settled rows stay). Returns whether anything moved.
  bool goTo(int applied);
  // Oldest first: the opened folder's edits, settled, done, then undone (next redo first).
  std::vector<HistoryRow> rows() const;
  int appliedRows() const;  // rows not undone
  int fixedRows() const;    // opened and settled rows: no undo reaches them
  // Edits done, or undone but redoable.
  bool hasEdits() const;
  // The strokes that made the current frames from the opened ones, in order.
  std::vector<Stroke> log() const;
  EditLog editLog() const { return {session_->settings(), log(), {}}; }
  // The opened folder's own edit log, and the ones before it (oldest first).
  const std::vector<EditLog>& openedLogs() const { return openedLogs_; }

  // ---- Saving
  // Unsaved edits: the frames differ from the opened ones or from the last save (mask steps
  // do not count: the mask is kept beside the folder, not in it).
  bool isDirty() const;
  // `<input>_<timestamp>` beside the input folder, never over anything on disk.
  std::filesystem::path defaultSaveTarget(std::chrono::system_clock::time_point now) const;
  // Writes the current frames to the new folder `target` (never over the input) with
  // edits.json: this document's strokes and, as "earlier", the opened folder's logs; then
  // the document counts as saved. Returns the written folder.
  std::filesystem::path save(const std::filesystem::path& target, const Progress& progress = {});
  const std::filesystem::path& lastSaved() const { return lastSaved_; }
  // What the last save could not copy (material files, sequence_writer.h).
  const std::vector<std::string>& lastSaveWarnings() const { return lastSaveWarnings_; }

 private:
  struct Drag {
    Stroke stroke;
    Points vertices, centers;
    StrokeReport report;
  };
  struct PaintDrag {
    std::string label;
    PaintMask before;
  };
  void pushStep(HistoryStep step);
  void applyStep(const HistoryStep& step, bool after);
  uint64_t lastEditId() const;
  void readOpenedLog();

  std::unique_ptr<EditSession> session_;
  std::filesystem::path inputFolder_;
  PaintMask mask_;
  EditHistory history_;
  uint64_t nextId_ = 1;
  // Edits dropped from the history by its cap: still applied, part of the log.
  std::vector<Stroke> settledLog_;
  uint64_t settledEditId_ = 0;
  uint64_t savedId_ = 0;  // lastEditId() at the last save (0: the opened frames)
  std::filesystem::path lastSaved_;
  std::vector<std::string> lastSaveWarnings_;
  int selected_ = -1;
  std::optional<MirrorPlane> mirror_;
  StrokeReport lastReport_;
  std::optional<Drag> drag_;
  std::optional<PaintDrag> paintDrag_;
  std::vector<EditLog> openedLogs_;
  std::string openedLogProblem_;
};

}  // namespace tvm
