#pragma once
// The editing half of the GUI's model: owns the EditSession made from the loaded sequence
// (when it has centers), the brush settings, the hovered and selected centers, the drag in
// progress with its live preview of the current frame, and the commit/save worker.
// Widgets write user input here and observe the signals; the viewer model shows the
// session's current frames after every change.
//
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

#include "pipeline/edit/edit_session.h"
#include "widgets/brush_panel.h"

namespace tvm {

class BackgroundJob;
class ViewerModel;

class EditController : public QObject {
  Q_OBJECT

 public:
  enum class Job { None, Commit, Save };

  explicit EditController(ViewerModel& model, QObject* parent = nullptr);
  ~EditController() override;

  bool hasSession() const { return session_ != nullptr; }
  // The session, for reading when no job runs (null without one).
  const EditSession* session() const { return session_.get(); }
  Job runningJob() const { return job_; }
  bool isBusy() const { return job_ != Job::None; }
  // Editing needs a session, no job running and no playback.
  bool canEdit() const { return session_ && !isBusy() && !playing_; }
  void setPlaying(bool playing);

  const BrushSettings& brushSettings() const { return brush_; }
  void setBrushSettings(const BrushSettings& settings);

  // Centers by index (the same body part in every frame); −1 for none.
  void setHoveredCenter(int center);
  int hoveredCenter() const { return hovered_; }
  void setSelectedCenter(int center);
  int selectedCenter() const { return selected_; }
  // The center the brush is shown around: the dragged one, else the hovered one.
  int focusCenter() const { return dragging_ ? dragCenter_ : hovered_; }
  // The current brush's weight of every center of `frame` around `effector` (as shown).
  std::vector<float> falloffWeights(int frame, int effector) const;

  // Dragging a center of the current frame. beginDrag selects it and is refused when
  // editing is off; dragTo previews the current frame with the center moved by
  // `translation` (world); endDrag commits the stroke to every frame on the worker.
  bool beginDrag(int center);
  void dragTo(const Eigen::Vector3f& translation);
  void endDrag();
  // Drops the drag and its preview without committing (the frame changed under it).
  void cancelDrag();
  bool isDragging() const { return dragging_; }
  const Eigen::Vector3f& dragTranslation() const { return dragTranslation_; }
  // The dragged frame as previewed (valid after previewChanged()).
  const Points& previewVertices() const { return previewVertices_; }
  const Points& previewCenters() const { return previewCenters_; }

  // Commits `stroke` on the worker; false when editing is off.
  bool commit(const Stroke& stroke);
  void cancelJob();
  // Blocks until the running job is done and its outcome delivered.
  void waitForJob();

  bool canUndo() const;
  bool canRedo() const;
  void undo();
  void redo();
  // Undoes or redoes until `done` steps are applied (the history dock's rows).
  void goToState(int done);
  // One line per step, oldest first, with its parameters; the first doneCount() are applied.
  QStringList historyTexts() const;
  int doneCount() const { return static_cast<int>(doneIds_.size()); }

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

 signals:
  void sessionChanged();
  void brushChanged();
  void hoverChanged(int center);
  void selectionChanged(int center);
  void previewChanged();
  void dragEnded();
  void busyChanged(bool busy);
  void jobProgress(double fraction, const QString& stage);
  void committed();
  void commitCancelled();
  void saved(const QString& folder);
  void historyChanged();
  void editedFramesChanged();
  void dirtyChanged(bool dirty);
  void editingEnabledChanged(bool enabled);
  void errorOccurred(const QString& message);

 private:
  void onSequenceChanged();
  void onJobFinished(bool cancelled, const QString& error);
  void showSessionFrames();
  void afterHistoryMove(bool wasDirty);
  void setJob(Job job);
  Stroke dragStroke() const;
  QString describeStroke(const Stroke& stroke) const;

  ViewerModel& model_;
  BackgroundJob* worker_;
  std::unique_ptr<EditSession> session_;
  BrushSettings brush_;
  Job job_ = Job::None;
  bool playing_ = false;
  int hovered_ = -1, selected_ = -1;

  bool dragging_ = false;
  int dragCenter_ = -1, dragFrame_ = 0;
  Eigen::Vector3f dragTranslation_ = Eigen::Vector3f::Zero();
  Points previewVertices_, previewCenters_;

  // The frames the viewer shows once something was edited: the first edit copies the
  // sequence, later ones overwrite vertices and centers in place (on the GUI thread, the
  // only one that reads it), so an undo does not copy every frame's triangles again.
  std::shared_ptr<Sequence> shown_;
  std::vector<float> editedFrames_;
  Stroke pending_;  // the stroke being committed
  QElapsedTimer jobClock_;
  double lastJobSeconds_ = 0;
  std::filesystem::path saving_, lastSaved_;
  // Mirrors of the session's history, so rows can name their parameters and the dirty
  // mark can tell the saved state: an id per applied step and per undone one.
  std::vector<Stroke> redoStrokes_;  // next redo at the back
  std::vector<uint64_t> doneIds_, redoIds_;
  uint64_t nextId_ = 1, savedId_ = 0;
};

}  // namespace tvm
