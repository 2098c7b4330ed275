#pragma once
// The editing half of the GUI's model: owns the EditSession made from the loaded sequence
// (when it has centers), the brush settings, the tool (move, rotate, scale), the hovered and
// selected centers, the drag in progress with its live preview of the current frame, and
// the worker for preparing the session, commits, saves and recovery.
// Widgets write user input here and observe the signals; the viewer model shows the
// session's current frames after every change.
//
// The session is built on the worker after a load (it copies the sequence) and its surface
// bindings are then built on a second worker in the background, which does not block edits
// (a commit binds whatever frames are still missing itself; bindings are thread-safe).
// While a commit or save runs on the worker the session belongs to it: every call here
// that would touch the session is refused (canEdit() is false), and the viewer keeps
// showing the frames from before, so playback and the camera keep working.
#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QStringList>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "app/gui/edit_session_for_qt.h"
#include "widgets/brush_panel.h"
#include "widgets/edit_tool.h"
#include "widgets/transform_panel.h"

namespace tvm {

class BackgroundJob;
class ViewerModel;

class EditController : public QObject {
  Q_OBJECT

 public:
  enum class Job { None, Prepare, Commit, Save, Recover };

  explicit EditController(ViewerModel& model, QObject* parent = nullptr);
  ~EditController() override;

  bool hasSession() const { return session_ != nullptr; }
  // The session, for reading when no job runs (null without one).
  const EditSession* session() const { return session_.get(); }
  Job runningJob() const { return job_; }
  bool isBusy() const { return job_ != Job::None; }
  // The running job for the progress bar ("Editing", "Saving", …).
  QString jobLabel() const;
  // Editing needs a session, no job running and no playback.
  bool canEdit() const { return session_ && !isBusy() && !playing_; }
  void setPlaying(bool playing);
  // True while the background binding of the session's surfaces runs.
  bool isBinding() const;
  // Every frame's surface is bound in the background after a load, unless that would hold
  // more than `bytes` (by default a quarter of the machine's memory): a long sequence of
  // large frames is then edited without it, each commit binding what it reaches. Applies
  // from the next session on.
  void setBindAheadBudget(size_t bytes) { bindAheadBudget_ = bytes; }
  // Whether the current session's frames are bound ahead (false: they are too large).
  bool bindsAhead() const { return bindsAhead_; }
  // Blocks until the session is ready (after a load) and the background binding is done.
  void waitUntilPrepared();

  const BrushSettings& brushSettings() const { return brush_; }
  // New surface settings rebuild the session (on the worker) while it has no edits;
  // otherwise they apply to the next session.
  void setBrushSettings(const BrushSettings& settings);

  EditTool tool() const { return tool_; }
  void setTool(EditTool tool);

  // Centers by index (the same body part in every frame); −1 for none.
  void setHoveredCenter(int center);
  int hoveredCenter() const { return hovered_; }
  // The selected center is the move tool's effector and the rotate and scale tools' pivot.
  void setSelectedCenter(int center);
  int selectedCenter() const { return selected_; }
  // The center the brush is shown around: the dragged one, else the hovered one.
  int focusCenter() const { return dragging_ ? dragCenter_ : hovered_; }
  // The current brush's weight of every center of `frame` around `effector` (as shown).
  std::vector<float> falloffWeights(int frame, int effector) const;

  // Dragging in the current frame with the current tool. beginDrag selects `center` (the
  // moved center, or the pivot) and is refused when editing is off; dragTo / dragRotate /
  // dragScale preview the current frame with the stroke so far; endDrag commits the stroke
  // to every frame on the worker.
  bool beginDrag(int center);
  void dragTo(const Eigen::Vector3f& translation);            // move tool (world)
  void dragRotate(const Eigen::Vector3f& axis, float angle);  // rotate tool (radians)
  void dragScale(float factor);                               // scale tool
  void endDrag();
  // Drops the drag and its preview without committing (the frame changed under it).
  void cancelDrag();
  bool isDragging() const { return dragging_; }
  int dragCenter() const { return dragCenter_; }
  const Eigen::Vector3f& dragTranslation() const { return dragTranslation_; }
  // The dragged frame as previewed (valid after previewChanged()).
  const Points& previewVertices() const { return previewVertices_; }
  const Points& previewCenters() const { return previewCenters_; }

  // The values of the stroke being dragged, else of the last committed one (for the
  // transform panel).
  TransformValues currentValues() const;
  // Commits typed values on the selected center in the current frame; `viewAxis` (towards
  // the viewer) is the axis of a View rotation. False when editing is off or no center is
  // selected.
  bool commitValues(const TransformValues& values, const Eigen::Vector3f& viewAxis);

  // Commits `stroke` on the worker; false when editing is off.
  bool commit(const Stroke& stroke);
  // Replays `log` (an autosaved edit log) on the worker, one undo step per stroke.
  bool recover(const EditLog& log);
  void cancelJob();
  // Blocks until the running job is done and its outcome delivered.
  void waitForJob();

  // The paint tool's mask (Brush::paint, Brush::locked; mask_painter.h). A change is an undo
  // step of its own among the edits, in the order the user made them, named `label` in the
  // history ("Paint weights 0.5"); within a paint drag (until endDrag) the changes merge
  // into one step. False when nothing changed or the mask cannot be painted now.
  struct Mask {
    std::vector<float> paint;     // empty: every weight 1
    std::vector<int32_t> locked;  // ascending
  };
  bool paintMask(Mask mask, const QString& label, bool drag);
  // The mask without an undo step (brought back from the last run).
  void restoreMask(Mask mask);
  bool isPainting() const { return strokeOpen_; }

  bool canUndo() const;
  bool canRedo() const;
  void undo();
  void redo();
  // Undoes or redoes until `done` steps are applied (the history dock's rows).
  void goToState(int done);
  // One line per step, oldest first, with its parameters; the first doneCount() are applied.
  QStringList historyTexts() const;
  int doneCount() const { return static_cast<int>(done_.size()); }
  // Strokes done or undone-but-redoable: the session's binding is then fixed.
  bool hasEdits() const;

  // Per frame, how far its centers were moved from the original tracking (the largest
  // offset), relative to the most edited frame: 0 unedited … 1. Empty without a session.
  const std::vector<float>& editedFrames() const { return editedFrames_; }

  // Unsaved edits: the state differs from the original or from the last save.
  bool isDirty() const;
  // `<input>_<timestamp>` beside the input folder (never the input itself).
  std::filesystem::path defaultSaveTarget() const;
  // Saves to `target` (a new folder) on the worker; saved() or errorOccurred() follows.
  bool startSave(const std::filesystem::path& target);
  const std::filesystem::path& lastSaved() const { return lastSaved_; }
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

  // A step of the undo sequence the Edit menu and the history dock drive: the session's edits
  // (mirrored, so rows can name their parameters and the dirty mark can tell the saved
  // state) interleaved with paint steps, which the session knows nothing about (the mask is
  // a brush setting, and src/pipeline has no Qt).
  struct Step {
    uint64_t id = 0;
    bool paint = false;  // a paint step; else the session's next edit in its log
    Mask before, after;  // of a paint step
    QString label;       // of a paint step
    int changed = 0;     // centers whose weight or lock the paint step changed
  };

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
  // The paint mask changed (painted, undone, redone or restored).
  void maskChanged();
  void editedFramesChanged();
  void dirtyChanged(bool dirty);
  void editingEnabledChanged(bool enabled);
  void bindingFinished();
  void errorOccurred(const QString& message);

 private:
  void onSequenceChanged();
  void onJobFinished(bool cancelled, const QString& error);
  void onPrepared();
  void startBinding();
  void stopWorkers();
  void showSessionFrames();
  void afterHistoryMove(bool wasDirty);
  void setJob(Job job);
  void updateDrag(Operation operation);
  Stroke dragStroke() const;
  void setMask(const Mask& mask);
  void endPaintStroke();
  uint64_t lastEditId() const;
  QString describeStroke(const Stroke& stroke) const;

  ViewerModel& model_;
  BackgroundJob* worker_;
  BackgroundJob* binder_;
  size_t bindAheadBudget_;
  bool bindsAhead_ = false;
  std::unique_ptr<EditSession> session_;
  // Filled by the Prepare job on the worker, taken over when it is done.
  struct PreparedSession {
    std::unique_ptr<EditSession> session;
    std::shared_ptr<Sequence> shown;
    double spacing = 0;  // mean center spacing (the default brush radius is 3 of them)
  };
  std::shared_ptr<PreparedSession> preparing_;
  BrushSettings brush_;
  EditTool tool_ = EditTool::Move;
  Job job_ = Job::None;
  bool playing_ = false;
  bool keepBrush_ = false;  // the session is rebuilt for new surface settings
  int hovered_ = -1, selected_ = -1;

  bool dragging_ = false;
  int dragCenter_ = -1, dragFrame_ = 0;
  Operation dragOperation_;
  Eigen::Vector3f dragTranslation_ = Eigen::Vector3f::Zero();
  Points previewVertices_, previewCenters_;

  // The frames the viewer shows: a copy of the sequence made on the worker with the
  // session, updated in place (on the GUI thread, the only one that reads it) for the frames
  // whose center state changed, so an edit or undo does not copy every frame.
  std::shared_ptr<Sequence> shown_;
  std::vector<CenterState> shownStates_;  // what shown_ shows, per frame
  std::vector<float> editedFrames_;
  Stroke pending_;  // the stroke being committed
  int recovering_ = 0;
  QElapsedTimer jobClock_;
  double lastJobSeconds_ = 0, lastShowSeconds_ = 0;
  int lastFramesUpdated_ = 0;
  std::filesystem::path saving_, lastSaved_;
  // The undo sequence (Step), and the edits undone (for their history rows).
  std::vector<Step> done_, undone_;  // the next undo / redo at the back
  std::vector<Stroke> redoStrokes_;  // the undone edits, next redo at the back
  uint64_t nextId_ = 1, savedId_ = 0;
  bool strokeOpen_ = false;  // a paint drag is under way
  uint64_t strokeStep_ = 0;  // the step it paints into (0: none yet)
};

}  // namespace tvm
