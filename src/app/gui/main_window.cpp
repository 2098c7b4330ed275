#include "app/gui/main_window.h"

#include <QAction>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QEventLoop>
#include <QFileDialog>
#include <QMessageBox>
#include <QSettings>
#include <QSignalBlocker>
#include <QStatusBar>

#include "app/gui/brush_overlay.h"
#include "app/gui/camera_fit.h"
#include "app/gui/center_visibility.h"
#include "app/gui/display_tool_bar.h"
#include "app/gui/dropped_folder.h"
#include "app/gui/edit_autosave.h"
#include "app/gui/edit_controller.h"
#include "app/gui/edit_docks.h"
#include "app/gui/edit_input.h"
#include "app/gui/edit_tool_actions.h"
#include "app/gui/inspect/inspect_workspace.h"
#include "app/gui/sequence_load_job.h"
#include "app/gui/track_dialog.h"
#include "app/gui/tracking_notice.h"
#include "app/gui/view_actions.h"
#include "app/gui/viewport_edit_input.h"
#include "app/gui/window_menus.h"
#include "app/gui/window_status_bar.h"
#include "widgets/brush_presenter.h"
#include "widgets/centers_presenter.h"
#include "widgets/mesh_presenter.h"
#include "widgets/timeline_widget.h"
#include "widgets/vtk_viewport.h"

namespace tvm {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("TVM Studio"));
  viewport_ = new VtkViewport(this);
  setCentralWidget(viewport_);
  mesh_ = std::make_unique<MeshPresenter>(viewport_->renderer());
  // Sprites: on llvmpipe a frame change with 1000 sphere glyphs costs ~20 ms more (the glyph
  // mapper rebuilds its instances), and at a few pixels across they look the same.
  centers_ =
      std::make_unique<CentersPresenter>(viewport_->renderer(), CentersPresenter::Style::Sprites);
  brush_ = std::make_unique<BrushPresenter>(viewport_->renderer());
  edit_ = new EditController(model_, this);
  tools_ = new EditToolActions(*edit_, this);
  tools_->setObjectName(QStringLiteral("editTools"));
  autosave_ = new EditAutosave(*edit_, model_, EditAutosave::askWithDialog(this), this);
  autosave_->setObjectName(QStringLiteral("autosave"));
  loader_ = new SequenceLoadJob(this);
  buildTimeline();
  errorReporter_ = [this](const QString& title, const QString& message) {
    QMessageBox::critical(this, title, message);
  };

  // Mesh display, standard views, reset and frame all (view_actions.h).
  viewActions_ = new ViewActions(
      *mesh_, *viewport_, [this](bool all) { fitCamera(all); }, this);
  viewActions_->setObjectName(QStringLiteral("viewActions"));
  menus_ = new WindowMenus(
      {*this, model_, *edit_, *timeline_, *viewport_, *centers_, *viewActions_, *tools_});
  display_ = new DisplayToolBar(*this, model_, *viewActions_);
  status_ = new WindowStatusBar(*statusBar(), model_, *mesh_, *edit_);
  saving_ = new SaveFlow(*this, *statusBar(), *edit_);
  buildEditing();
  // Its toolbar button and File menu item come with it.
  inspect_ =
      new InspectWorkspace({*this, model_, *viewport_, *centers_, *mesh_, *edit_, *timeline_});
  setAcceptDrops(true);  // a sequence folder dropped on the window opens

  connectViewer();
  connectEditing();
  connectMenus();
  mesh_->setOpacity(model_.meshOpacity());
  onSequenceChanged();
  timeline_->setTimeWindow(edit_->brushSettings().carry.window);
  updateEditActions();
  restoreLayout();
}

MainWindow::~MainWindow() {
  // The worker may hold the session, and the picking callbacks point here: both stop now,
  // before the model and the presenters go.
  edit_->jobs().cancel();
  edit_->jobs().wait();
  delete inspect_;    // its presenters go before the renderer's owner
  delete editInput_;  // resets the picking callbacks
}

void MainWindow::buildTimeline() {
  timeline_ = new TimelineWidget(this);
  auto* dock = new QDockWidget(tr("Timeline"), this);
  dock->setObjectName(QStringLiteral("timeline"));
  dock->setWidget(timeline_);
  dock->setFeatures(QDockWidget::NoDockWidgetFeatures);
  dock->setTitleBarWidget(new QWidget(dock));  // no title: it is a bar
  addDockWidget(Qt::BottomDockWidgetArea, dock);
}

void MainWindow::setUnsavedChangesHook(UnsavedChangesHook hook) {
  saving_->setUnsavedChangesHook(std::move(hook));
}

// The docks, the brush overlay and mouse editing with the current tool
// (viewport_edit_input.h); anywhere else the click orbits the camera as before.
void MainWindow::buildEditing() {
  docks_ = new EditDocks(*this, *edit_, model_, *viewport_, *tools_);
  docks_->addToViewMenu(menus_->viewMenu());
  overlay_ = std::make_unique<BrushOverlay>(*edit_, model_, *centers_, *brush_, docks_->painter());
  editInput_ = new ViewportEditInput(*viewport_, *centers_, *edit_, model_, this);
  editInput_->setPainter([this](int center) { return docks_->paintAt(center); });
  // Strokes reach only the centers drawn (center_visibility.h says why).
  auto visibility = std::make_shared<const CenterVisibility>(model_, *mesh_, viewport_->renderer());
  editInput_->setPaintable([visibility](int center) { return visibility->isDrawn(center); });
}

void MainWindow::restoreLayout() {
  resize(1280, 800);
  // The layout the user left: window size and where the docks were.
  const QSettings settings;
  restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
  restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
}

// User input goes to the model, and the model updates the widgets.
void MainWindow::connectViewer() {
  connect(timeline_, &TimelineWidget::frameRequested, &model_, &ViewerModel::setCurrentFrame);
  connect(&model_, &ViewerModel::sequenceChanged, this, &MainWindow::onSequenceChanged);
  connect(&model_, &ViewerModel::currentFrameChanged, this, &MainWindow::onFrameChanged);
  connect(&model_, &ViewerModel::meshOpacityChanged, this, [this](double opacity) {
    mesh_->setOpacity(opacity);
    viewport_->render();
  });
  connect(&model_, &ViewerModel::centersVisibleChanged, this, [this](bool visible) {
    centers_->setVisible(visible);
    viewport_->render();
  });
  connect(&model_, &ViewerModel::framesReplaced, this,
          [this] { onFrameChanged(model_.currentFrame()); });
  connect(loader_, &SequenceLoadJob::progress, status_, &WindowStatusBar::setProgress);
  connect(loader_, &SequenceLoadJob::loaded, this, &MainWindow::onLoaded);
  connect(loader_, &SequenceLoadJob::failed, this, &MainWindow::onLoadFailed);
}

// The editing widgets drive the controller; its signals update the window.
void MainWindow::connectEditing() {
  connect(timeline_, &TimelineWidget::playingChanged, edit_, &EditController::setPlaying);
  auto redrawBrush = [this] {
    updateBrushView();
    viewport_->render();
  };
  connect(edit_, &EditController::brushChanged, this, [this, redrawBrush] {
    timeline_->setTimeWindow(edit_->brushSettings().carry.window);
    redrawBrush();
  });
  connect(&edit_->input(), &EditInput::hoverChanged, this, redrawBrush);
  connect(edit_, &EditController::selectionChanged, this, redrawBrush);
  connect(docks_, &EditDocks::overlayChanged, this, redrawBrush);
  connect(&edit_->input(), &EditInput::previewChanged, this, [this, redrawBrush] {
    if (const Frame* current = model_.frame()) {
      mesh_->setMesh(edit_->input().previewVertices(), current->triangles, current->surface);
      mesh_->setOpacity(model_.meshOpacity());
      centers_->setCenters(edit_->input().previewCenters());
    }
    redrawBrush();
  });
  connect(edit_, &EditController::historyChanged, this, &MainWindow::updateEditActions);
  connect(edit_, &EditController::dirtyChanged, this, &MainWindow::updateTitle);
  connect(edit_, &EditController::editedFramesChanged, this,
          [this] { timeline_->setFrameMarks(edit_->shown().editedFrames()); });
  connect(edit_, &EditController::sessionChanged, this, [this] {
    updateTitle();
    updateEditActions();
  });
  connect(&edit_->jobs(), &EditJobs::busyChanged, this, &MainWindow::updateEditActions);
  connect(edit_, &EditController::editingEnabledChanged, this, &MainWindow::updateEditActions);
  connect(edit_, &EditController::errorOccurred, this, [this](const QString& message) {
    if (errorReporter_) errorReporter_(tr("Editing failed"), message);
  });
}

void MainWindow::connectMenus() {
  connect(menus_, &WindowMenus::openRequested, this, &MainWindow::chooseFolder);
  connect(menus_, &WindowMenus::recentRequested, this, &MainWindow::openAfterConfirm);
  connect(menus_, &WindowMenus::saveRequested, saving_, &SaveFlow::save);
  connect(menus_, &WindowMenus::saveAsRequested, saving_, &SaveFlow::chooseFolder);
  connect(menus_, &WindowMenus::trackRequested, this, &MainWindow::showTrackDialog);
}

QAction* MainWindow::undoAction() const {
  return menus_->undo();
}

QAction* MainWindow::redoAction() const {
  return menus_->redo();
}

void MainWindow::chooseFolder() {
  if (!saving_->confirmDiscard()) return;
  const QString start = model_.folder().isEmpty() ? QDir::homePath() : model_.folder();
  const QString folder = QFileDialog::getExistingDirectory(this, tr("Open sequence folder"), start);
  if (!folder.isEmpty()) openFolder(folder);
}

bool MainWindow::openFolder(const QString& folder) {
  if (folder.isEmpty()) return false;
  timeline_->pause();
  status_->showProgress(tr("Loading %p%"));
  statusBar()->showMessage(tr("Loading %1…").arg(QDir::toNativeSeparators(folder)));
  loader_->start(folder);
  return true;
}

bool MainWindow::isLoading() const {
  return loader_->isRunning();
}

void MainWindow::showSequence(std::shared_ptr<const Sequence> sequence, const QString& folder) {
  onLoaded(std::move(sequence), folder, {});
}

void MainWindow::onLoaded(std::shared_ptr<const Sequence> sequence, const QString& folder,
                          const QStringList& warnings) {
  status_->hideProgress();
  menus_->rememberFolder(folder);
  model_.setSequence(std::move(sequence), folder);
  // The only place the camera follows the data: the whole sequence, so nothing leaves the
  // view when it plays (a jump's head at its top); Ctrl+R fits the current frame.
  fitCamera(true);
  const bool notice = !trackingNotice_.isEmpty() && folder == trackingNoticeFolder_;
  status_->showLoaded(warnings, notice ? trackingNotice_ : QString());
  trackingNotice_.clear();
  emit sequenceLoaded();
}

void MainWindow::onLoadFailed(const QString& folder, const QString& message) {
  status_->hideProgress();
  statusBar()->showMessage(tr("Could not open %1").arg(QDir::toNativeSeparators(folder)));
  emit loadFailed(message);
  if (errorReporter_) errorReporter_(tr("Could not open the sequence"), message);
}

void MainWindow::onSequenceChanged() {
  const Sequence* sequence = model_.sequence().get();
  {
    const QSignalBlocker blocker(timeline_);
    timeline_->pause();
    timeline_->setFrameCount(model_.frameCount());
    timeline_->setFps(sequence ? sequence->fps : 30.0);
  }
  // Glyph size is fixed per sequence from the first frame, so it does not pulse in playback.
  if (sequence && sequence->hasCenters()) {
    centers_->setRadius(CentersPresenter::suggestedRadius(*sequence->frames.front().centers));
  }
  updateTitle();
  status_->clearCommitReport();  // the timings were of the previous sequence's edits
  if (!sequence) {
    mesh_->clear();
    centers_->clear();
  }
  status_->update();
}

void MainWindow::onFrameChanged(int frame) {
  // Blocks its own signals. The scrubber and the status labels follow fast frame changes at
  // ~10 Hz: a frame where only the viewport changed costs Qt far less to show.
  timeline_->setFrame(frame, TimelineWidget::Redraw::RateLimited);
  if (const Frame* current = model_.frame()) {
    mesh_->setMesh(current->vertices, current->triangles, current->surface);
    mesh_->setOpacity(model_.meshOpacity());
    if (current->centers) {
      centers_->setCenters(*current->centers);
    } else {
      centers_->clear();
    }
  }
  status_->requestUpdate();
  updateBrushView();
  viewport_->render();  // the camera stays where the user put it
}

void MainWindow::updateBrushView() {
  // Called while the constructor builds the window, before the docks exist.
  if (overlay_) overlay_->update();
}

// A non-modal notice and, once the tracked folder has loaded, the same words after the load's
// status message.
void MainWindow::showTrackingNotice(const QString& folder) {
  trackingNotice_ = trackingConvergenceNotice(folder);
  trackingNoticeFolder_ = folder;
  if (trackingNotice_.isEmpty()) return;
  statusBar()->showMessage(trackingNotice_);
  showTrackingNoticeBox(this, trackingNotice_);
}

void MainWindow::showTrackDialog() {
  if (!model_.sequence() || edit_->isBusy()) return;
  auto* dialog = new TrackDialog(model_.sequence(), model_.folder(), this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  connect(dialog, &TrackDialog::tracked, this, [this](const QString& folder) {
    showTrackingNotice(folder);
    openAfterConfirm(folder);
  });
  dialog->open();
}

void MainWindow::updateTitle() {
  const Sequence* sequence = model_.sequence().get();
  // [*] is where Qt puts the unsaved-changes mark.
  setWindowTitle(sequence ? tr("%1[*] — TVM Studio").arg(QString::fromStdString(sequence->name))
                          : tr("TVM Studio"));
  setWindowModified(edit_->isDirty());
}

void MainWindow::updateEditActions() {
  menus_->updateEnabled();
  docks_->updateEnabled();
}

bool MainWindow::save() {
  return saving_->save();
}

bool MainWindow::saveAs(const std::filesystem::path& target) {
  return saving_->saveAs(target);
}

void MainWindow::openAfterConfirm(const QString& folder) {
  if (saving_->confirmDiscard()) openFolder(folder);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (!droppedFolder(event->mimeData()).isEmpty()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const QString folder = droppedFolder(event->mimeData());
  if (folder.isEmpty()) return;
  event->acceptProposedAction();
  openAfterConfirm(folder);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!saving_->confirmDiscard()) {
    event->ignore();
    return;
  }
  edit_->jobs().cancel();
  edit_->jobs().wait();
  QSettings settings;
  settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
  settings.setValue(QStringLiteral("window/state"), saveState());
  autosave_->clear();  // a clean exit: the edits were saved or let go
  event->accept();
}

QStringList MainWindow::recentFolders() const {
  return WindowMenus::recentFolders();
}

bool MainWindow::waitUntilReady() {
  QEventLoop wait;
  bool failed = false;
  if (loader_->isRunning()) {
    const auto loaded = connect(this, &MainWindow::sequenceLoaded, &wait, &QEventLoop::quit);
    const auto lost = connect(this, &MainWindow::loadFailed, &wait, [&] {
      failed = true;
      wait.quit();
    });
    wait.exec();
    disconnect(loaded);
    disconnect(lost);
  }
  if (failed) return false;
  // The queued outcome of a job cannot arrive between this check and exec().
  if (edit_->jobs().running() == EditJobs::Job::Prepare) {
    connect(&edit_->jobs(), &EditJobs::busyChanged, &wait, [&wait](bool busy) {
      if (!busy) wait.quit();
    });
    wait.exec();
  }
  return true;
}

void MainWindow::fitCamera(bool wholeSequence) {
  fitCameraTo(*viewport_, model_, wholeSequence);
}

}  // namespace tvm
