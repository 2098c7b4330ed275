#pragma once
// The workstation's main window: the VTK viewport in the middle (mesh, centers overlay,
// brush and selection), the timeline at the bottom, the editing docks (brush, transform,
// history, paint), the tool and display toolbars, menus, and the status bar with the job
// progress. It builds those (buildMenus, buildToolBar, buildStatusBar, buildEditDocks) and
// wires them (connectViewer, connectEditing) to the ViewerModel and the EditController,
// the adapter of the edit document; widgets never talk to each other, and updating a
// widget from the model blocks its signals.
#include <QMainWindow>
#include <QString>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>

#include "app/gui/viewer_model.h"

class QAction;
class QCheckBox;
class QLabel;
class QMenu;
class QProgressBar;
class QSlider;
class QToolButton;

namespace tvm {

class BrushPanel;
class BrushPresenter;
class EditAutosave;
class EditToolActions;
class ElidedLabel;
class CentersPresenter;
class EditController;
class HistoryPanel;
class InspectWorkspace;
class MaskPainter;
class MaskPanel;
class MeshPresenter;
class SequenceLoadJob;
class PenPressureBrush;
class RateLimitedCall;
class TimelineWidget;
class ViewActions;
class TransformDock;
class ViewportEditInput;
class VtkViewport;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  // Shows a load error to the user. The default is a modal QMessageBox; tests replace it.
  using ErrorReporter = std::function<void(const QString& title, const QString& message)>;

  // What to do with unsaved edits before closing. The default asks with a QMessageBox;
  // tests answer themselves.
  enum class UnsavedAnswer { Save, Discard, Cancel };
  using UnsavedChangesHook = std::function<UnsavedAnswer()>;

  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // Starts loading `folder` on a worker thread; sequenceLoaded() or loadFailed() follows.
  // False when it could not start (empty path).
  bool openFolder(const QString& folder);
  // Runs the event loop until the last openFolder has loaded (or failed) and the editing
  // document is prepared: the window then shows the sequence's own brush, history and
  // status (what --screenshot captures). False when the load failed.
  bool waitUntilReady();
  // Shows an in-memory sequence at once, as a finished load would.
  void showSequence(std::shared_ptr<const Sequence> sequence, const QString& folder = {});
  bool isLoading() const;
  // Fits the camera to the current frame, or to the union of all frames (View menu).
  void fitCamera(bool wholeSequence);

  void setErrorReporter(ErrorReporter reporter) { errorReporter_ = std::move(reporter); }
  void setUnsavedChangesHook(UnsavedChangesHook hook) { unsavedHook_ = std::move(hook); }

  // File > Save: a new timestamped folder beside the input. Save As: `target` (a new
  // folder). Both run on the worker; false when a save cannot start now.
  bool save();
  // Folders opened before, newest first (QSettings "recent/folders", at most 8).
  QStringList recentFolders() const;
  bool saveAs(const std::filesystem::path& target);

  ViewerModel& model() { return model_; }
  VtkViewport* viewport() const { return viewport_; }
  TimelineWidget* timeline() const { return timeline_; }
  MeshPresenter& meshPresenter() { return *mesh_; }
  CentersPresenter& centersPresenter() { return *centers_; }
  BrushPresenter& brushPresenter() { return *brush_; }
  EditController& editController() { return *edit_; }
  BrushPanel* brushPanel() const { return brushPanel_; }
  // The status bar's permanent report of the last commit's time per stage.
  ElidedLabel* commitTimingsLabel() const { return commitLabel_; }
  HistoryPanel* historyPanel() const { return historyPanel_; }
  // The Paint dock and the paint tool's model (weights and locks, mask_painter.h).
  MaskPanel* maskPanel() const { return maskPanel_; }
  MaskPainter* maskPainter() const { return painter_; }
  TransformDock* transformDock() const { return transformDock_; }
  EditToolActions* toolActions() const { return tools_; }
  EditAutosave& autosave() { return *autosave_; }
  // Sequence > Track…: opens the tracking dialog (a TrackDialog child of the window).
  QAction* trackAction() const { return track_; }
  QAction* undoAction() const { return undo_; }
  QAction* redoAction() const { return redo_; }
  QToolButton* cancelButton() const { return cancel_; }
  QProgressBar* progressBar() const { return progress_; }
  QSlider* opacitySlider() const { return opacity_; }
  ViewActions* viewActions() const { return viewActions_; }
  int currentFrame() const { return model_.currentFrame(); }

 signals:
  void sequenceLoaded();
  void loadFailed(const QString& message);

 private:
  void connectViewer();
  void connectEditing();
  void buildMenus();
  void buildToolBar();
  void buildStatusBar();
  void chooseFolder();

  void onSequenceChanged();
  void onFrameChanged(int frame);
  void onOpacityChanged(double opacity);
  void onLoadProgress(double fraction, const QString& stage);
  void onLoaded(std::shared_ptr<const Sequence> sequence, const QString& folder,
                const QStringList& warnings);
  void onLoadFailed(const QString& folder, const QString& message);

  void updateStatus();
  void updateTitle();
  void updateEditActions();
  void updateBrushView();
  void showEdited();
  void buildEditDocks();
  void installPicking();
  void showTrackDialog();
  // After a Track… job: says which frames stopped at the iteration cap (tracking_notice.h).
  void showTrackingNotice(const QString& folder);
  void chooseSaveFolder();
  bool confirmDiscard();
  void rememberFolder(const QString& folder);
  void updateRecentMenu();

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  ViewerModel model_;
  VtkViewport* viewport_;
  std::unique_ptr<MeshPresenter> mesh_;
  std::unique_ptr<CentersPresenter> centers_;
  std::unique_ptr<BrushPresenter> brush_;
  EditController* edit_;
  ViewportEditInput* editInput_ = nullptr;
  EditToolActions* tools_ = nullptr;
  EditAutosave* autosave_ = nullptr;
  TransformDock* transformDock_ = nullptr;
  QAction* track_ = nullptr;
  BrushPanel* brushPanel_ = nullptr;
  HistoryPanel* historyPanel_ = nullptr;
  MaskPanel* maskPanel_ = nullptr;
  MaskPainter* painter_ = nullptr;
  QAction* undo_ = nullptr;
  QAction* redo_ = nullptr;
  QAction* save_ = nullptr;
  QAction* saveAs_ = nullptr;
  QToolButton* cancel_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QMenu* viewMenu_ = nullptr;
  ViewActions* viewActions_ = nullptr;
  InspectWorkspace* inspect_ = nullptr;  // the QA workspace (inspect/inspect_workspace.h)
  PenPressureBrush* pen_ = nullptr;
  UnsavedChangesHook unsavedHook_;
  TimelineWidget* timeline_;
  QSlider* opacity_ = nullptr;
  QCheckBox* showCenters_ = nullptr;
  QLabel* nameLabel_ = nullptr;
  QLabel* frameLabel_ = nullptr;
  QLabel* countsLabel_ = nullptr;
  ElidedLabel* commitLabel_ = nullptr;
  // The frame and vertex counts follow playback at ~10 Hz (rate_limited_call.h says why).
  RateLimitedCall* statusRedraw_ = nullptr;
  QProgressBar* progress_ = nullptr;
  SequenceLoadJob* loader_;
  ErrorReporter errorReporter_;
  QString trackingNotice_, trackingNoticeFolder_;  // shown again once that folder loads
};

}  // namespace tvm
