#pragma once
// The GUI's adapter to the edit document (pipeline/edit/edit_document.h), which owns every
// piece of editing state: the session, the paint mask, the selection, the one undo history,
// the drag in progress and the saved state. This class runs the document's long calls on
// workers (preparing the document after a load, commits, saves, recovery), turns their
// outcomes into signals, and keeps what only the GUI needs: the tool and brush settings the
// panels chose, the hovered center, and the copy of the frames the viewer shows.
//
// The document is built on the worker after a load (it copies the sequence) and its surface
// bindings are then built on a second worker in the background, which does not block edits
// (a commit binds whatever frames are still missing itself; bindings are thread-safe).
// While a commit or save runs on the worker the document belongs to it: every call here
// that would touch it is refused (canEdit() is false), and the viewer keeps showing the
// frames from before, so playback and the camera keep working.
#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QStringList>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "app/gui/shown_frames.h"
#include "pipeline/edit/edit_document.h"
#include "widgets/brush_panel.h"
#include "widgets/edit_tool.h"

namespace tvm {

class BackgroundJob;
class ViewerModel;
struct PreparedDocument;

class EditController : public QObject {
  Q_OBJECT

 public:
  enum class Job { None, Prepare, Commit, Save, Recover };
  using Mask = PaintMask;

  explicit EditController(ViewerModel& model, QObject* parent = nullptr);
  ~EditController() override;

  bool hasSession() const { return document_ != nullptr; }
  // The document and its session, for reading when no job runs (null without one).
  const EditDocument* document() const { return document_.get(); }
  const EditSession* session() const { return document_ ? &document_->session() : nullptr; }
  Job runningJob() const { return job_; }
  bool isBusy() const { return job_ != Job::None; }
  // The running job for the progress bar ("Editing", "Saving", …).
  QString jobLabel() const;
  // Editing needs a document, no job running and no playback.
  bool canEdit() const { return document_ && !isBusy() && !playing_; }
  void setPlaying(bool playing);
  // True while the background binding of the session's surfaces runs.
  bool isBinding() const;
  // Every frame's surface is bound in the background after a load, unless that would hold
  // more than `bytes` (by default a quarter of the machine's memory): a long sequence of
  // large frames is then edited without it, each commit binding what it reaches. Applies
  // from the next document on.
  void setBindAheadBudget(size_t bytes) { bindAheadBudget_ = bytes; }
  // Whether the current session's frames are bound ahead (false: they are too large).
  bool bindsAhead() const { return bindsAhead_; }
  // Blocks until the document is ready (after a load) and the background binding is done.
  void waitUntilPrepared();

  // The brush panel's settings with the document's mask in the brush (what a stroke uses).
  BrushSettings brushSettings() const;
  // New surface settings rebuild the session (on the worker) while it has no edits;
  // otherwise they apply to the next document. The mask is the document's: the settings'
  // paint and locks are ignored (they change through paintMask).
  void setBrushSettings(const BrushSettings& settings);

  EditTool tool() const { return tool_; }
  void setTool(EditTool tool);

  // Centers by index (the same body part in every frame); −1 for none.
  void setHoveredCenter(int center);
  int hoveredCenter() const { return hovered_; }
  // The selected center is the move tool's effector and the rotate and scale tools' pivot.
  void setSelectedCenter(int center);
  int selectedCenter() const { return document_ ? document_->selected() : -1; }
  // The center the brush is shown around: the dragged one, else the hovered one.
  int focusCenter() const { return isDragging() ? dragCenter() : hovered_; }
  // The current brush's weight of every center of `frame` around `effector` (as shown).
  std::vector<float> falloffWeights(int frame, int effector) const;

  // Dragging in the current frame with the current tool (the document's drag). beginDrag
  // selects `center` (the moved center, or the pivot) and is refused when editing is off;
  // dragTo / dragRotate / dragScale preview the current frame with the stroke so far;
  // endDrag commits the stroke to every frame on the worker.
  bool beginDrag(int center);
  void dragTo(const Eigen::Vector3f& translation);            // move tool (world)
  void dragRotate(const Eigen::Vector3f& axis, float angle);  // rotate tool (radians)
  void dragScale(float factor);                               // scale tool
  void endDrag();
  // A VR controller's 6-DoF grab of `center` in the current frame, whatever the tool: a
  // RigidEffector drag that dragRigid previews and endDrag commits as any other.
  bool beginGrab(int center);
  void dragRigid(const RigidEffector& motion);
  // Drops the drag and its preview without committing (the frame changed under it).
  void cancelDrag();
  bool isDragging() const { return document_ && document_->isDragging(); }
  int dragCenter() const;
  Eigen::Vector3f dragTranslation() const;
  // The dragged frame as previewed (valid after previewChanged(), while dragging).
  const Points& previewVertices() const { return document_->previewVertices(); }
  const Points& previewCenters() const { return document_->previewCenters(); }

  // Commits `stroke` (made with strokeOf) on the worker; false when editing is off.
  bool commit(const Stroke& stroke);
  // A stroke of the current brush and carry in the current frame (with the document's mask).
  Stroke strokeOf(Operation operation) const;
  // Replays `log` (an autosaved edit log) on the worker, one undo step per stroke.
  bool recover(const EditLog& log);
  void cancelJob();
  // Blocks until the running job is done and its outcome delivered.
  void waitForJob();

  // The paint tool's mask: a change is an undo step of its own among the edits, named
  // `label` in the history ("Paint weights 0.5"); within a paint drag (until endDrag) the
  // changes merge into one step. False when the mask cannot be painted now.
  bool paintMask(Mask mask, const QString& label, bool drag);
  // The mask without an undo step (brought back from the last run).
  void restoreMask(Mask mask);
  bool isPainting() const { return document_ && document_->isPainting(); }

  bool canUndo() const;
  bool canRedo() const;
  void undo();
  void redo();
  // Undoes or redoes until `done` rows are applied (the history dock's rows).
  void goToState(int done);
  // One line per row, oldest first; the first doneCount() are applied, of which the first
  // fixedCount() cannot be undone (the opened folder's edits, and steps beyond the cap).
  QStringList historyTexts() const;
  int doneCount() const { return document_ ? document_->appliedRows() : 0; }
  int fixedCount() const { return document_ ? document_->fixedRows() : 0; }
  // Strokes done or undone-but-redoable: the session's binding is then fixed.
  bool hasEdits() const { return document_ && document_->hasEdits(); }

  // Per frame, how far its centers were moved from the original tracking (the largest
  // offset), relative to the most edited frame: 0 unedited … 1. Empty without a session.
  const std::vector<float>& editedFrames() const { return shown_.editedFrames(); }

  // Unsaved edits: the state differs from the opened one or from the last save.
  bool isDirty() const { return document_ && document_->isDirty(); }
  // `<input>_<timestamp>` beside the input folder (never the input itself).
  std::filesystem::path defaultSaveTarget() const;
  // Saves to `target` (a new folder) on the worker; saved() or errorOccurred() follows.
  bool startSave(const std::filesystem::path& target);
  std::filesystem::path lastSaved() const;
  // Wall time of the last finished commit or save, for the status bar.
  double lastJobSeconds() const { return lastJobSeconds_; }
  // The last commit's time per stage (the session's own figures) and the time the GUI took
  // afterwards to show the edited frames.
  CommitTimings lastCommitTimings() const;
  double lastShowSeconds() const { return lastShowSeconds_; }
  // "Edit applied in 0.03 s: carry 2 ms, spread 5 ms, …" for the status bar.
  QString commitReport() const;
  // How many frames the last update of the shown frames copied (only edited ones are).
  int lastFramesUpdated() const { return lastFramesUpdated_; }

 signals:
  void sessionChanged();
  void brushChanged();
  void toolChanged(tvm::EditTool tool);
  void hoverChanged(int center);
  void selectionChanged(int center);
  void previewChanged();
  void dragEnded();
  void busyChanged(bool busy);
  void jobProgress(double fraction, const QString& stage);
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
  void bindingFinished();
  void errorOccurred(const QString& message);

 private:
  void onSequenceChanged();
  // A new session with the brush's surface settings, in the document on the worker.
  void rebuildSession();
  void onJobFinished(bool cancelled, const QString& error);
  void onPrepared();
  void startBinding();
  void stopWorkers();
  void showSessionFrames();
  void afterHistoryMove(bool wasDirty, const PaintMask& maskBefore);
  void setJob(Job job);
  void updateDrag(Operation operation);
  bool startDrag(int center, Operation operation);

  ViewerModel& model_;
  BackgroundJob* worker_;
  BackgroundJob* binder_;
  size_t bindAheadBudget_;
  bool bindsAhead_ = false;
  std::unique_ptr<EditDocument> document_;
  // Filled by the Prepare job on the worker, taken over when it is done.
  std::shared_ptr<PreparedDocument> preparing_;
  BrushSettings brush_;  // the panels' choice; its mask is unused (the document's counts)
  EditTool tool_ = EditTool::Move;
  Job job_ = Job::None;
  bool playing_ = false;
  int hovered_ = -1;

  ShownFrames shown_;              // what the viewer shows
  std::shared_ptr<int> replayed_;  // strokes the Recover job committed
  QElapsedTimer jobClock_;
  double lastJobSeconds_ = 0, lastShowSeconds_ = 0;
  int lastFramesUpdated_ = 0;
  std::filesystem::path saving_;
};

}  // namespace tvm
