#pragma once
// The GUI's adapter to the edit document (pipeline/edit/edit_document.h), which owns every
// piece of editing state: the session, the paint mask, the selection, the one undo history,
// the drag in progress and the saved state. This class runs the document's long calls on
// workers (edit_jobs.h: preparing the document after a load, commits, saves, recovery) and
// turns their outcomes into signals. Beside it: the input side (edit_input.h: the tool, the
// hover and the drag), the brush settings the panels chose, and the copy of the frames the
// viewer shows (shown_frames.h).
//
// The document is built on the worker after a load (it copies the sequence) and its surface
// bindings are then built on a second worker in the background, which does not block edits
// (a commit binds whatever frames are still missing itself; bindings are thread-safe).
// While a commit or save runs on the worker the document belongs to it: every call here
// that would touch it is refused (canEdit() is false), and the viewer keeps showing the
// frames from before, so playback and the camera keep working.
#include <QObject>
#include <QString>
#include <QStringList>
#include <filesystem>
#include <memory>
#include <vector>

#include "app/gui/edit_jobs.h"
#include "app/gui/shown_frames.h"
#include "pipeline/edit/brush_settings.h"
#include "pipeline/edit/edit_document.h"

namespace tvm {

class EditInput;
class ViewerModel;
struct PreparedDocument;

// The history dock's rows, oldest first: the first `applied` are applied, of which the
// first `fixed` cannot be undone (the opened folder's edits, and steps beyond the cap).
struct HistoryRows {
  QStringList texts;
  int applied = 0;
  int fixed = 0;
};

class EditController : public QObject {
  Q_OBJECT

 public:
  explicit EditController(ViewerModel& model, QObject* parent = nullptr);
  ~EditController() override;

  bool hasSession() const { return document_ != nullptr; }
  // The document and its session, for reading when no job runs (null without one).
  const EditDocument* document() const { return document_.get(); }
  const EditSession* session() const { return document_ ? &document_->session() : nullptr; }
  EditJobs& jobs() const { return *jobs_; }
  EditInput& input() const { return *input_; }
  // What the viewer shows, how much each frame is edited (the timeline's marks) and how
  // long the last update took.
  const ShownFrames& shown() const { return shown_; }

  bool isBusy() const { return jobs_->isBusy(); }
  // Editing needs a document, no job running and no playback.
  bool canEdit() const { return document_ && !isBusy() && !playing_; }
  void setPlaying(bool playing);

  // The brush panel's settings with the document's mask in the brush (what a stroke uses).
  BrushSettings brushSettings() const;
  // New surface settings rebuild the session (on the worker) while it has no edits;
  // otherwise they apply to the next document. The mask is the document's: the settings'
  // paint and locks are ignored (they change through changeMask and painting).
  void setBrushSettings(const BrushSettings& settings);

  // The selected center is the move tool's effector and the rotate and scale tools' pivot.
  void setSelectedCenter(int center);
  int selectedCenter() const { return document_ ? document_->selected() : -1; }
  // The current brush's weight of every center of `frame` around `effector`, as shown (the
  // preview's centers while that frame is dragged). Empty when there is nothing to weigh.
  std::vector<float> falloffWeights(int frame, int effector) const;

  // A stroke of the current brush and carry in the current frame (with the document's mask).
  Stroke strokeOf(Operation operation) const;
  // Commits `stroke` (made with strokeOf) on the worker; false when editing is off.
  bool commit(const Stroke& stroke);
  // Replays `log` (an autosaved edit log) on the worker, one undo step per stroke.
  bool recover(const EditLog& log);

  // The mask as one undo step of its own among the edits, named `label` in the history
  // ("Clear locks"); a paint drag is EditInput::paint. False when it cannot change now.
  bool changeMask(PaintMask mask, const QString& label);
  // The mask without an undo step (brought back from the last run).
  void restoreMask(PaintMask mask);

  bool canUndo() const;
  bool canRedo() const;
  void undo();
  void redo();
  // Undoes or redoes until `applied` rows are applied (the history dock's rows).
  void goToState(int applied);
  // Empty without a document or while a job runs.
  HistoryRows history() const;

  // Unsaved edits: the state differs from the opened one or from the last save.
  bool isDirty() const { return document_ && document_->isDirty(); }
  // Saves to `target` (a new folder) on the worker; saved() or errorOccurred() follows.
  bool startSave(const std::filesystem::path& target);

 signals:
  void sessionChanged();
  void brushChanged();
  void selectionChanged(int center);
  void committed();
  void commitCancelled();
  void recovered(int strokes);
  void saved(const QString& folder);
  void historyChanged();
  // An undo or redo moved the history to `applied` rows (the status bar says so).
  void historyMoved(bool back, int applied);
  // The paint mask changed (painted, undone, redone or restored).
  void maskChanged();
  void editedFramesChanged();
  void dirtyChanged(bool dirty);
  void editingEnabledChanged(bool enabled);
  void errorOccurred(const QString& message);

 private:
  void onSequenceChanged();
  // A new session with the brush's surface settings, in the document on the worker.
  void rebuildSession();
  void onJobFinished(EditJobs::Job job, bool cancelled, const QString& error);
  void onPrepared();
  void onCommitted(bool cancelled, const QString& error);
  void showSessionFrames();
  void afterHistoryMove(bool wasDirty, const PaintMask& maskBefore);
  // Says editingEnabledChanged when canEdit() changed since the last time.
  void updateEditingEnabled();

  ViewerModel& model_;
  EditJobs* jobs_;
  EditInput* input_;
  std::unique_ptr<EditDocument> document_;
  // Filled by the Prepare job on the worker, taken over when it is done.
  std::shared_ptr<PreparedDocument> preparing_;
  BrushSettings brush_;  // the panels' choice; its mask is unused (the document's counts)
  bool playing_ = false;
  bool editingEnabled_ = false;  // canEdit() as last said

  ShownFrames shown_;              // what the viewer shows
  std::shared_ptr<int> replayed_;  // strokes the Recover job committed
  std::filesystem::path saving_;
};

}  // namespace tvm
