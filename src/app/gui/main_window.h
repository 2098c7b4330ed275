#pragma once
// The workstation's main window: the VTK viewport in the middle (mesh, centers overlay,
// brush and selection), the timeline at the bottom, the editing docks (edit_docks.h), the
// tool and display toolbars, the menus (window_menus.h) and the status bar with the job
// progress (window_status_bar.h). The constructor builds one area after another, each in its
// own builder, and wires them to the ViewerModel and the EditController, the adapter of the
// edit document; widgets never talk to each other, and updating a widget from the model
// blocks its signals. Tests find the parts by object name (findChild).
#include <QMainWindow>
#include <QString>
#include <filesystem>
#include <functional>
#include <memory>

#include "app/gui/save_flow.h"
#include "app/gui/viewer_model.h"

class QAction;

namespace tvm {

class BrushOverlay;
class BrushPresenter;
class CentersPresenter;
class DisplayToolBar;
class EditAutosave;
class EditController;
class InspectWorkspace;
class EditDocks;
class EditToolActions;
class MeshPresenter;
class SequenceLoadJob;
class TimelineWidget;
class ViewActions;
class ViewportEditInput;
class VtkViewport;
class WindowMenus;
class WindowStatusBar;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  // Shows a load error to the user. The default is a modal QMessageBox; tests replace it.
  using ErrorReporter = std::function<void(const QString& title, const QString& message)>;

  // What to do with unsaved edits before closing (save_flow.h). The default asks with a
  // QMessageBox; tests answer themselves.
  using UnsavedAnswer = SaveFlow::UnsavedAnswer;
  using UnsavedChangesHook = SaveFlow::UnsavedChangesHook;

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
  void setUnsavedChangesHook(UnsavedChangesHook hook);

  // File > Save: a new timestamped folder beside the input. Save As: `target` (a new
  // folder). Both run on the worker; false when a save cannot start now.
  bool save();
  // Folders opened before, newest first (QSettings "recent/folders", at most 8).
  QStringList recentFolders() const;
  bool saveAs(const std::filesystem::path& target);

  ViewerModel& model() { return model_; }
  VtkViewport* viewport() const { return viewport_; }
  TimelineWidget* timeline() const { return timeline_; }
  // The presenters draw into the viewport's renderer (no QObjects, so no findChild).
  MeshPresenter& meshPresenter() { return *mesh_; }
  CentersPresenter& centersPresenter() { return *centers_; }
  BrushPresenter& brushPresenter() { return *brush_; }
  EditController& editController() { return *edit_; }
  // Edit > Undo and Redo, which VR mode's buttons trigger as the keys do.
  QAction* undoAction() const;
  QAction* redoAction() const;
  int currentFrame() const { return model_.currentFrame(); }

 signals:
  void sequenceLoaded();
  void loadFailed(const QString& message);

 private:
  void buildTimeline();
  void buildEditing();
  void connectViewer();
  void connectEditing();
  void connectMenus();
  void restoreLayout();

  void onSequenceChanged();
  void onFrameChanged(int frame);
  void onLoaded(std::shared_ptr<const Sequence> sequence, const QString& folder,
                const QStringList& warnings);
  void onLoadFailed(const QString& folder, const QString& message);

  void updateTitle();
  void updateEditActions();
  void updateBrushView();
  void chooseFolder();
  void showTrackDialog();
  // After a Track… job: says which frames stopped at the iteration cap (tracking_notice.h).
  void showTrackingNotice(const QString& folder);
  // Opens `folder` once unsaved edits are saved or let go.
  void openAfterConfirm(const QString& folder);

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
  ViewActions* viewActions_ = nullptr;
  InspectWorkspace* inspect_ = nullptr;  // the QA workspace (inspect/inspect_workspace.h)
  WindowMenus* menus_ = nullptr;
  DisplayToolBar* display_ = nullptr;
  WindowStatusBar* status_ = nullptr;
  SaveFlow* saving_ = nullptr;
  EditDocks* docks_ = nullptr;
  std::unique_ptr<BrushOverlay> overlay_;
  TimelineWidget* timeline_ = nullptr;
  SequenceLoadJob* loader_;
  ErrorReporter errorReporter_;
  QString trackingNotice_, trackingNoticeFolder_;  // shown again once that folder loads
};

}  // namespace tvm
