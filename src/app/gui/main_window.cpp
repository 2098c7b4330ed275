#include "app/gui/main_window.h"

#include <QAction>
#include <QCheckBox>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QEventLoop>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QKeySequence>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QSettings>
#include <QSignalBlocker>
#include <QSlider>
#include <QStatusBar>
#include <QToolBar>
#include <QToolButton>
#include <QUrl>
#include <limits>

#include "app/gui/center_visibility.h"
#include "app/gui/edit_autosave.h"
#include "app/gui/edit_controller.h"
#include "app/gui/edit_tool_actions.h"
#include "app/gui/inspect/inspect_workspace.h"
#include "app/gui/mask_painter.h"
#include "app/gui/pen_pressure_brush.h"
#include "app/gui/sequence_load_job.h"
#include "app/gui/track_dialog.h"
#include "app/gui/tracking_notice.h"
#include "app/gui/transform_dock.h"
#include "app/gui/view_actions.h"
#include "app/gui/viewport_edit_input.h"
#include "pipeline/edit/falloff.h"
#include "widgets/brush_panel.h"
#include "widgets/brush_presenter.h"
#include "widgets/center_picking_style.h"
#include "widgets/centers_presenter.h"
#include "widgets/elided_label.h"
#include "widgets/history_panel.h"
#include "widgets/mask_panel.h"
#include "widgets/mesh_presenter.h"
#include "widgets/rate_limited_call.h"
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
  autosave_ = new EditAutosave(*edit_, model_, EditAutosave::askWithDialog(this), this);

  timeline_ = new TimelineWidget(this);
  auto* timelineDock = new QDockWidget(tr("Timeline"), this);
  timelineDock->setObjectName(QStringLiteral("timeline"));
  timelineDock->setWidget(timeline_);
  timelineDock->setFeatures(QDockWidget::NoDockWidgetFeatures);
  timelineDock->setTitleBarWidget(new QWidget(timelineDock));  // no title: it is a bar
  addDockWidget(Qt::BottomDockWidgetArea, timelineDock);

  loader_ = new SequenceLoadJob(this);
  errorReporter_ = [this](const QString& title, const QString& message) {
    QMessageBox::critical(this, title, message);
  };
  unsavedHook_ = [this] {
    const auto answer = QMessageBox::question(
        this, tr("Unsaved edits"), tr("The sequence has unsaved edits. Save them first?"),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    return answer == QMessageBox::Save      ? UnsavedAnswer::Save
           : answer == QMessageBox::Discard ? UnsavedAnswer::Discard
                                            : UnsavedAnswer::Cancel;
  };

  buildMenus();
  buildToolBar();
  buildStatusBar();
  buildEditDocks();
  installPicking();
  pen_ = new PenPressureBrush(*viewport_, *edit_, *brushPanel_, this);
  // Its toolbar button and File menu item come with it.
  inspect_ =
      new InspectWorkspace({*this, model_, *viewport_, *centers_, *mesh_, *edit_, *timeline_});
  setAcceptDrops(true);  // a sequence folder dropped on the window opens

  connectViewer();
  connectEditing();
  connect(loader_, &SequenceLoadJob::progress, this, &MainWindow::onLoadProgress);
  connect(loader_, &SequenceLoadJob::loaded, this, &MainWindow::onLoaded);
  connect(loader_, &SequenceLoadJob::failed, this, &MainWindow::onLoadFailed);

  onOpacityChanged(model_.meshOpacity());
  onSequenceChanged();
  brushPanel_->setSettings(edit_->brushSettings());
  timeline_->setTimeWindow(edit_->brushSettings().carry.window);
  updateEditActions();
  resize(1280, 800);
  // The layout the user left: window size and where the docks were.
  const QSettings settings;
  restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
  restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
}

MainWindow::~MainWindow() {
  // The worker may hold the session, and the picking callbacks point here: both stop now,
  // before the model and the presenters go.
  edit_->cancelJob();
  edit_->waitForJob();
  delete inspect_;    // its presenters go before the renderer's owner
  delete editInput_;  // resets the picking callbacks
}

// User input goes to the model, and the model updates the widgets.
void MainWindow::connectViewer() {
  connect(timeline_, &TimelineWidget::frameRequested, &model_, &ViewerModel::setCurrentFrame);
  connect(opacity_, &QSlider::valueChanged, this, [this](int value) {
    viewActions_->alphaEdited();  // moving the alpha asks for a see-through mesh
    model_.setMeshOpacity(value / 100.0);
  });
  connect(showCenters_, &QCheckBox::toggled, &model_, &ViewerModel::setCentersVisible);
  connect(&model_, &ViewerModel::sequenceChanged, this, &MainWindow::onSequenceChanged);
  connect(&model_, &ViewerModel::currentFrameChanged, this, &MainWindow::onFrameChanged);
  connect(&model_, &ViewerModel::meshOpacityChanged, this, &MainWindow::onOpacityChanged);
  connect(&model_, &ViewerModel::centersVisibleChanged, this, [this](bool visible) {
    const QSignalBlocker blocker(showCenters_);
    showCenters_->setChecked(visible);
    centers_->setVisible(visible);
    viewport_->render();
  });
}

// The editing widgets drive the controller; its signals update the window.
void MainWindow::connectEditing() {
  connect(&model_, &ViewerModel::framesReplaced, this, &MainWindow::showEdited);
  connect(timeline_, &TimelineWidget::playingChanged, edit_, &EditController::setPlaying);
  connect(brushPanel_, &BrushPanel::settingsEdited, edit_, &EditController::setBrushSettings);
  connect(historyPanel_, &HistoryPanel::stateRequested, edit_, &EditController::goToState);
  connect(cancel_, &QToolButton::clicked, edit_, &EditController::cancelJob);

  connect(edit_, &EditController::brushChanged, this, [this] {
    // A pen stroke's pressure-scaled brush is not the user's setting: the dock keeps theirs.
    if (!pen_->isScaling()) brushPanel_->setSettings(edit_->brushSettings());  // blocks signals
    timeline_->setTimeWindow(edit_->brushSettings().carry.window);
    updateBrushView();
    viewport_->render();
  });
  connect(edit_, &EditController::hoverChanged, this, [this] {
    updateBrushView();
    viewport_->render();
  });
  connect(edit_, &EditController::selectionChanged, this, [this] {
    updateBrushView();
    viewport_->render();
  });
  connect(edit_, &EditController::previewChanged, this, [this] {
    if (const Frame* current = model_.frame()) {
      mesh_->setMesh(edit_->previewVertices(), current->triangles, current->surface);
      mesh_->setOpacity(model_.meshOpacity());
      centers_->setCenters(edit_->previewCenters());
    }
    updateBrushView();
    viewport_->render();
  });
  connect(edit_, &EditController::historyChanged, this, [this] {
    historyPanel_->setHistory(edit_->historyTexts(), edit_->doneCount(), edit_->fixedCount());
    brushPanel_->setSurfaceFixed(edit_->hasEdits());
    updateEditActions();
  });
  connect(edit_, &EditController::dirtyChanged, this, &MainWindow::updateTitle);
  connect(edit_, &EditController::editedFramesChanged, this,
          [this] { timeline_->setFrameMarks(edit_->editedFrames()); });
  connect(edit_, &EditController::sessionChanged, this, [this] {
    updateTitle();
    updateEditActions();
  });
  connect(edit_, &EditController::busyChanged, this, [this](bool busy) {
    if (busy) {
      progress_->setValue(0);
      progress_->setFormat(edit_->jobLabel() + QStringLiteral(" %p%"));
    }
    progress_->setVisible(busy);
    cancel_->setVisible(busy);
    updateEditActions();
  });
  connect(edit_, &EditController::editingEnabledChanged, this, &MainWindow::updateEditActions);
  connect(edit_, &EditController::jobProgress, this, &MainWindow::onLoadProgress);
  // The last commit's time per stage stays in view (a temporary message went away and was
  // cut off on narrow windows); the tooltip holds it whole when it is elided.
  connect(edit_, &EditController::committed, this,
          [this] { commitLabel_->setText(edit_->commitReport()); });
  // After an undo or redo the last commit's figures no longer describe the state.
  connect(edit_, &EditController::historyMoved, this, [this](bool back, int applied) {
    const int rows = static_cast<int>(edit_->historyTexts().size());
    commitLabel_->setText(back ? tr("Undone: %1 of %2 steps applied.").arg(applied).arg(rows)
                               : tr("Redone: %1 of %2 steps applied.").arg(applied).arg(rows));
  });
  connect(edit_, &EditController::commitCancelled, this,
          [this] { statusBar()->showMessage(tr("Edit cancelled; nothing changed."), 4000); });
  connect(edit_, &EditController::saved, this, [this](const QString& folder) {
    QString message = tr("Saved to %1 in %2 s.")
                          .arg(QDir::toNativeSeparators(folder))
                          .arg(edit_->lastJobSeconds(), 0, 'f', 2);
    // Material files that could not be copied along (sequence_writer.h).
    QStringList warnings;
    for (const std::string& warning : edit_->lastSaveWarnings())
      warnings << QString::fromStdString(warning);
    if (!warnings.isEmpty())
      message += QLatin1Char(' ') + tr("%n warning(s): ", "", int(warnings.size())) +
                 warnings.join(QStringLiteral("; "));
    statusBar()->showMessage(message);
  });
  connect(edit_, &EditController::errorOccurred, this, [this](const QString& message) {
    if (errorReporter_) errorReporter_(tr("Editing failed"), message);
  });
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open folder…"), this, &MainWindow::chooseFolder);
  open->setShortcut(QKeySequence::Open);
  recentMenu_ = file->addMenu(tr("Open &recent"));
  updateRecentMenu();
  save_ = file->addAction(tr("&Save"), this, [this] { save(); });
  save_->setShortcut(QKeySequence::Save);
  save_->setToolTip(tr("Save the edited sequence to a new folder beside the input"));
  saveAs_ = file->addAction(tr("Save &As…"), this, &MainWindow::chooseSaveFolder);
  saveAs_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  undo_ = edit->addAction(tr("&Undo"), this, [this] { edit_->undo(); });
  undo_->setShortcut(QKeySequence::Undo);
  redo_ = edit->addAction(tr("&Redo"), this, [this] { edit_->redo(); });
  // Ctrl+Shift+Z and Ctrl+Y both, whatever the platform's standard one is.
  QList<QKeySequence> redoKeys = QKeySequence::keyBindings(QKeySequence::Redo);
  for (const QKeySequence& key :
       {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)}) {
    if (!redoKeys.contains(key)) redoKeys << key;
  }
  redo_->setShortcuts(redoKeys);

  edit->addSeparator();
  tools_->addTo(nullptr, edit);

  QMenu* sequence = menuBar()->addMenu(tr("&Sequence"));
  track_ = sequence->addAction(tr("&Track…"), this, &MainWindow::showTrackDialog);
  track_->setToolTip(tr("Track volume centers through the sequence into a new folder"));

  QMenu* view = viewMenu_ = menuBar()->addMenu(tr("&View"));
  // Mesh display, standard views, reset and frame all (view_actions.h).
  viewActions_ = new ViewActions(
      *mesh_, *viewport_, [this](bool all) { fitCamera(all); }, this);
  viewActions_->addToMenu(view);
  QAction* glyphs = view->addAction(tr("Centers as sphere &glyphs"));
  glyphs->setCheckable(true);
  glyphs->setToolTip(tr("Real spheres instead of shaded sprites (slower playback)"));
  connect(glyphs, &QAction::toggled, this, [this](bool on) {
    centers_->setStyle(on ? CentersPresenter::Style::Glyphs : CentersPresenter::Style::Sprites);
    viewport_->render();
  });

  QMenu* playback = menuBar()->addMenu(tr("&Playback"));
  auto add = [&](const QString& name, const QKeySequence& key, auto slot) {
    QAction* action = playback->addAction(name, this, slot);
    action->setShortcut(key);
    action->setShortcutContext(Qt::WindowShortcut);
  };
  add(tr("&Play / pause"), QKeySequence(Qt::Key_Space), [this] { timeline_->togglePlay(); });
  add(tr("&Next frame"), QKeySequence(Qt::Key_Right),
      [this] { model_.setCurrentFrame(model_.currentFrame() + 1); });
  add(tr("P&revious frame"), QKeySequence(Qt::Key_Left),
      [this] { model_.setCurrentFrame(model_.currentFrame() - 1); });
  add(tr("&First frame"), QKeySequence(Qt::Key_Home), [this] { model_.setCurrentFrame(0); });
  add(tr("&Last frame"), QKeySequence(Qt::Key_End),
      [this] { model_.setCurrentFrame(model_.frameCount() - 1); });
}

void MainWindow::buildToolBar() {
  QToolBar* bar = addToolBar(tr("Display"));
  bar->setObjectName(QStringLiteral("display"));
  bar->setMovable(false);
  bar->addWidget(new QLabel(tr(" Mesh opacity "), bar));
  opacity_ = new QSlider(Qt::Horizontal, bar);
  opacity_->setRange(0, 100);
  opacity_->setMaximumWidth(180);
  opacity_->setToolTip(tr("Mesh opacity: lower it to see the centers inside the body"));
  bar->addWidget(opacity_);
  bar->addSeparator();
  showCenters_ = new QCheckBox(tr("Centers"), bar);
  showCenters_->setChecked(model_.centersVisible());
  bar->addWidget(showCenters_);
  bar->addSeparator();
  viewActions_->addToToolBar(bar);
}

void MainWindow::buildStatusBar() {
  // Elided when the window is narrow, instead of cut off (elided_label.h).
  nameLabel_ = new ElidedLabel(Qt::ElideMiddle, this);
  frameLabel_ = new ElidedLabel(Qt::ElideRight, this);
  countsLabel_ = new ElidedLabel(Qt::ElideRight, this);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1000);
  progress_->setMaximumWidth(220);
  progress_->setTextVisible(true);
  progress_->hide();
  cancel_ = new QToolButton(this);
  cancel_->setText(tr("Cancel"));
  cancel_->setToolTip(tr("Stop the running edit or save; nothing changes"));
  cancel_->hide();
  commitLabel_ = new ElidedLabel(Qt::ElideRight, this);
  commitLabel_->setObjectName(QStringLiteral("commitReport"));
  statusBar()->addPermanentWidget(commitLabel_, 1);
  statusBar()->addPermanentWidget(progress_);
  statusBar()->addPermanentWidget(cancel_);
  statusBar()->addPermanentWidget(nameLabel_);
  statusBar()->addPermanentWidget(frameLabel_);
  statusBar()->addPermanentWidget(countsLabel_);
  statusRedraw_ = new RateLimitedCall(
      100, [this] { updateStatus(); }, this);
}

void MainWindow::chooseFolder() {
  if (!confirmDiscard()) return;
  const QString start = model_.folder().isEmpty() ? QDir::homePath() : model_.folder();
  const QString folder = QFileDialog::getExistingDirectory(this, tr("Open sequence folder"), start);
  if (!folder.isEmpty()) openFolder(folder);
}

bool MainWindow::openFolder(const QString& folder) {
  if (folder.isEmpty()) return false;
  timeline_->pause();
  progress_->setValue(0);
  progress_->setFormat(tr("Loading %p%"));
  progress_->show();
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

void MainWindow::onLoadProgress(double fraction, const QString& stage) {
  progress_->setValue(static_cast<int>(fraction * 1000.0));
  if (!stage.isEmpty()) progress_->setFormat(stage + QStringLiteral(" %p%"));
}

void MainWindow::onLoaded(std::shared_ptr<const Sequence> sequence, const QString& folder,
                          const QStringList& warnings) {
  progress_->hide();
  rememberFolder(folder);
  model_.setSequence(std::move(sequence), folder);
  // The only place the camera follows the data: the whole sequence, so nothing leaves the
  // view when it plays (a jump's head at its top); Ctrl+R fits the current frame.
  fitCamera(true);
  const Sequence* loaded = model_.sequence().get();
  QString message;
  if (loaded && loaded->frames.empty()) {
    message = tr("The sequence has no frames.");
  } else if (loaded && !loaded->hasCenters()) {
    message = tr("No centers: the sequence needs tracking before editing (Sequence > Track…).");
  } else {
    message = tr("Loaded %n frame(s).", "", model_.frameCount());
  }
  if (!warnings.isEmpty()) {
    message += QLatin1Char(' ') + tr("%n warning(s): ", "", static_cast<int>(warnings.size())) +
               warnings.join(QStringLiteral("; "));
  }
  if (!trackingNotice_.isEmpty() && folder == trackingNoticeFolder_)
    message += QLatin1Char(' ') + trackingNotice_;
  trackingNotice_.clear();
  statusBar()->showMessage(message);
  emit sequenceLoaded();
}

void MainWindow::onLoadFailed(const QString& folder, const QString& message) {
  progress_->hide();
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
  commitLabel_->clear();  // the timings were of the previous sequence's edits
  if (!sequence) {
    mesh_->clear();
    centers_->clear();
  }
  updateStatus();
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
  statusRedraw_->request();
  updateBrushView();
  viewport_->render();  // the camera stays where the user put it
}

void MainWindow::showEdited() {
  onFrameChanged(model_.currentFrame());
}

void MainWindow::buildEditDocks() {
  brushPanel_ = new BrushPanel(this);
  auto* brushDock = new QDockWidget(tr("Brush"), this);
  brushDock->setObjectName(QStringLiteral("brush"));
  brushDock->setWidget(brushPanel_);
  addDockWidget(Qt::RightDockWidgetArea, brushDock);

  historyPanel_ = new HistoryPanel(this);
  auto* historyDock = new QDockWidget(tr("History"), this);
  historyDock->setObjectName(QStringLiteral("history"));
  historyDock->setWidget(historyPanel_);
  addDockWidget(Qt::RightDockWidgetArea, historyDock);

  maskPanel_ = new MaskPanel(this);
  auto* paintDock = new QDockWidget(tr("Paint"), this);
  paintDock->setObjectName(QStringLiteral("paint"));
  paintDock->setWidget(maskPanel_);
  // A tab beside the history, so the right docks keep their sizes; the paint tool raises it.
  tabifyDockWidget(historyDock, paintDock);
  historyDock->raise();
  connect(edit_, &EditController::toolChanged, paintDock, [paintDock](EditTool tool) {
    if (tool == EditTool::Paint) paintDock->raise();
  });
  painter_ = new MaskPainter(*edit_, model_, *maskPanel_, this);
  connect(painter_, &MaskPainter::viewChanged, this, [this] {
    updateBrushView();
    viewport_->render();
  });

  viewMenu_->addSeparator();
  viewMenu_->addAction(brushDock->toggleViewAction());
  viewMenu_->addAction(historyDock->toggleViewAction());
  viewMenu_->addAction(paintDock->toggleViewAction());
  maskPanel_->addColoringActions(viewMenu_->addMenu(tr("&Colour centers by")));

  transformDock_ = new TransformDock(*edit_, model_, *viewport_, this);
  addDockWidget(Qt::RightDockWidgetArea, transformDock_);
  viewMenu_->addAction(transformDock_->toggleViewAction());

  QToolBar* tools = addToolBar(tr("Tools"));
  tools->setObjectName(QStringLiteral("tools"));
  tools_->addTo(tools, nullptr);
}

// Mouse editing with the current tool (viewport_edit_input.h); anywhere else the click
// orbits the camera as before.
void MainWindow::installPicking() {
  editInput_ = new ViewportEditInput(*viewport_, *centers_, *edit_, model_, this);
  editInput_->setPainter([this](int center) { return painter_->paintAt(center); });
  // Strokes reach only the centers drawn (center_visibility.h says why).
  auto visibility = std::make_shared<const CenterVisibility>(model_, *mesh_, viewport_->renderer());
  editInput_->setPaintable([visibility](int center) { return visibility->isDrawn(center); });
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
    if (confirmDiscard()) openFolder(folder);
  });
  dialog->open();
}

// The centers overlay coloured by the brush's weights around the focus center, the brush
// radius around it, and the hover and selection highlights.
void MainWindow::updateBrushView() {
  const Frame* frame = model_.frame();
  const bool dragging = edit_->isDragging();
  auto position = [&](int center) -> std::optional<Eigen::Vector3d> {
    if (center < 0) return std::nullopt;
    if (dragging) return edit_->previewCenters().row(center).transpose().cast<double>();
    if (!frame || !frame->centers || center >= frame->centers->rows()) return std::nullopt;
    return frame->centers->row(center).transpose().cast<double>();
  };
  const double glyph = centers_->radius();
  const int focus = edit_->focusCenter();
  const auto focusAt = position(focus);
  // The painted weights or the lock mask, when chosen or while painting (mask_painter.h).
  const CenterColoring coloring = painter_->coloring();
  if (coloring != CenterColoring::Falloff && edit_->hasSession() && model_.centersVisible()) {
    const PaintMask painted = maskOf(edit_->brushSettings().brush);
    const int count = centers_->centerCount();
    ScalarQuantity mask;
    const bool weights = coloring == CenterColoring::PaintedWeights;
    mask.values = weights ? paintedWeights(painted, count) : lockFlags(painted, count);
    mask.colorMap = weights ? ColorMap::Viridis : ColorMap::Mask;
    const std::string name = weights ? "paint" : "locks";
    centers_->setQuantity(name, std::move(mask));
    centers_->setActiveQuantity(name);
    brush_->hideRadius();
    if (focusAt) {
      if (edit_->tool() == EditTool::Paint) brush_->showRadius(*focusAt, painter_->radius());
      brush_->showHover(*focusAt, glyph);
    } else {
      brush_->hideHover();
    }
  } else if (focusAt && model_.centersVisible()) {
    ScalarQuantity weights;
    weights.values = edit_->falloffWeights(model_.currentFrame(), focus);
    weights.colorMap = ColorMap::Viridis;
    if (static_cast<int>(weights.values.size()) == centers_->centerCount()) {
      centers_->setQuantity("falloff", std::move(weights));
      centers_->setActiveQuantity("falloff");
    }
    const Falloff& falloff = edit_->brushSettings().brush.falloff;
    if (falloff.shape == FalloffShape::Constant) {
      brush_->hideRadius();
    } else {
      brush_->showRadius(*focusAt, falloff.radius);
    }
    brush_->showHover(*focusAt, glyph);
  } else {
    centers_->setActiveQuantity({});
    brush_->hideRadius();
    brush_->hideHover();
  }
  if (const auto selectedAt = position(edit_->selectedCenter());
      selectedAt && model_.centersVisible()) {
    brush_->showSelected(*selectedAt, glyph);
  } else {
    brush_->hideSelected();
  }
}

void MainWindow::updateTitle() {
  const Sequence* sequence = model_.sequence().get();
  // [*] is where Qt puts the unsaved-changes mark.
  setWindowTitle(sequence ? tr("%1[*] — TVM Studio").arg(QString::fromStdString(sequence->name))
                          : tr("TVM Studio"));
  setWindowModified(edit_->isDirty());
}

void MainWindow::updateEditActions() {
  undo_->setEnabled(edit_->canUndo());
  redo_->setEnabled(edit_->canRedo());
  const bool canSave = edit_->hasSession() && !edit_->isBusy();
  track_->setEnabled(model_.sequence() != nullptr && !edit_->isBusy());
  save_->setEnabled(canSave);
  saveAs_->setEnabled(canSave);
  historyPanel_->setEnabled(edit_->hasSession() && !edit_->isBusy());
}

bool MainWindow::save() {
  return saveAs(edit_->defaultSaveTarget());
}

bool MainWindow::saveAs(const std::filesystem::path& target) {
  if (!edit_->startSave(target)) return false;
  statusBar()->showMessage(
      tr("Saving to %1…").arg(QDir::toNativeSeparators(QString::fromStdString(target.string()))));
  return true;
}

void MainWindow::chooseSaveFolder() {
  const QString suggested = QString::fromStdString(edit_->defaultSaveTarget().string());
  // A new folder's name: the save refuses existing folders, so no directory chooser.
  const QString folder =
      QFileDialog::getSaveFileName(this, tr("Save the sequence as a new folder"), suggested,
                                   QString(), nullptr, QFileDialog::DontConfirmOverwrite);
  if (!folder.isEmpty()) saveAs(QFile::encodeName(folder).toStdString());
}

// True when there is nothing unsaved or the user let it go (or saved it).
bool MainWindow::confirmDiscard() {
  if (!edit_->isDirty()) return true;
  switch (unsavedHook_ ? unsavedHook_() : UnsavedAnswer::Discard) {
    case UnsavedAnswer::Discard:
      return true;
    case UnsavedAnswer::Cancel:
      return false;
    case UnsavedAnswer::Save:
      break;
  }
  if (edit_->isBusy()) edit_->waitForJob();
  if (!save()) return false;
  edit_->waitForJob();
  return !edit_->isDirty();
}

namespace {

// The one local folder a drag carries, or empty.
QString droppedFolder(const QMimeData* mime) {
  if (!mime || !mime->hasUrls() || mime->urls().size() != 1) return {};
  const QUrl url = mime->urls().front();
  if (!url.isLocalFile() || !QFileInfo(url.toLocalFile()).isDir()) return {};
  return url.toLocalFile();
}

}  // namespace

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (!droppedFolder(event->mimeData()).isEmpty()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const QString folder = droppedFolder(event->mimeData());
  if (folder.isEmpty()) return;
  event->acceptProposedAction();
  if (confirmDiscard()) openFolder(folder);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!confirmDiscard()) {
    event->ignore();
    return;
  }
  edit_->cancelJob();
  edit_->waitForJob();
  QSettings settings;
  settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
  settings.setValue(QStringLiteral("window/state"), saveState());
  autosave_->clear();  // a clean exit: the edits were saved or let go
  event->accept();
}

QStringList MainWindow::recentFolders() const {
  return QSettings().value(QStringLiteral("recent/folders")).toStringList();
}

void MainWindow::rememberFolder(const QString& folder) {
  if (folder.isEmpty()) return;
  QStringList folders = recentFolders();
  folders.removeAll(folder);
  folders.prepend(folder);
  while (folders.size() > 8)
    folders.removeLast();
  QSettings().setValue(QStringLiteral("recent/folders"), folders);
  updateRecentMenu();
}

void MainWindow::updateRecentMenu() {
  recentMenu_->clear();
  const QStringList folders = recentFolders();
  for (const QString& folder : folders) {
    recentMenu_->addAction(QDir::toNativeSeparators(folder), this, [this, folder] {
      if (confirmDiscard()) openFolder(folder);
    });
  }
  recentMenu_->setEnabled(!folders.isEmpty());
}

void MainWindow::onOpacityChanged(double opacity) {
  {
    const QSignalBlocker blocker(opacity_);
    opacity_->setValue(static_cast<int>(opacity * 100.0 + 0.5));
  }
  mesh_->setOpacity(opacity);
  viewport_->render();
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
  if (edit_->runningJob() == EditController::Job::Prepare) {
    connect(edit_, &EditController::busyChanged, &wait, [&wait](bool busy) {
      if (!busy) wait.quit();
    });
    wait.exec();
  }
  return true;
}

void MainWindow::fitCamera(bool wholeSequence) {
  const Sequence* sequence = model_.sequence().get();
  if (!sequence || sequence->frames.empty()) {
    viewport_->resetCamera();
    return;
  }
  Eigen::Vector3f low = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  Eigen::Vector3f high = Eigen::Vector3f::Constant(std::numeric_limits<float>::lowest());
  auto include = [&](const Frame& frame) {
    if (frame.vertices.rows() == 0) return;
    low = low.cwiseMin(Eigen::Vector3f(frame.vertices.colwise().minCoeff()));
    high = high.cwiseMax(Eigen::Vector3f(frame.vertices.colwise().maxCoeff()));
  };
  if (wholeSequence) {
    for (const Frame& frame : sequence->frames)
      include(frame);
  } else if (const Frame* current = model_.frame()) {
    include(*current);
  }
  if ((low.array() > high.array()).any()) {
    viewport_->resetCamera();
    return;
  }
  const double bounds[6] = {low.x(), high.x(), low.y(), high.y(), low.z(), high.z()};
  viewport_->resetCamera(bounds);
}

void MainWindow::updateStatus() {
  const Sequence* sequence = model_.sequence().get();
  if (!sequence) {
    nameLabel_->setText(tr("No sequence"));
    frameLabel_->clear();
    countsLabel_->clear();
    return;
  }
  nameLabel_->setText(QString::fromStdString(sequence->name));
  // From 0, as the CLI, --frame and edit logs count.
  frameLabel_->setText(
      tr("Frame %1 of 0–%2").arg(model_.currentFrame()).arg(model_.frameCount() - 1));
  const Frame* frame = model_.frame();
  const qlonglong vertices = frame ? frame->vertices.rows() : 0;
  QString counts =
      sequence->hasCenters()
          ? tr("%1 vertices, %2 centers").arg(vertices).arg(sequence->centersPerFrame())
          : tr("%1 vertices, no centers").arg(vertices);
  // A frame whose file names a texture that cannot be read says so (the tooltip says which).
  const QString problem = QString::fromStdString(mesh_->lookProblem());
  if (!problem.isEmpty()) counts += tr(", texture not shown");
  countsLabel_->setText(counts);
  countsLabel_->setToolTip(problem);
}

}  // namespace tvm
