#include "app/gui/inspect/inspect_workspace.h"

#include <QAction>
#include <QDir>
#include <QDockWidget>
#include <QEvent>
#include <QFile>
#include <QFileDialog>
#include <QItemSelectionModel>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QSignalBlocker>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QToolBar>
#include <algorithm>
#include <cmath>

#include "app/gui/background_job.h"
#include "app/gui/edit_controller.h"
#include "app/gui/inspect/inspect_review.h"
#include "app/gui/inspect/inspect_scene.h"
#include "app/gui/inspect/inspect_state_paths.h"
#include "app/gui/inspect/outliers_model.h"
#include "app/gui/inspect/qa_report_export.h"
#include "app/gui/viewer_model.h"
#include "pipeline/model/error.h"
#include "pipeline/quality/worst_centers.h"
#include "widgets/centers_presenter.h"
#include "widgets/frame_metrics_chart.h"
#include "widgets/inspect_controls.h"
#include "widgets/metric_histogram_chart.h"
#include "widgets/review_panel.h"
#include "widgets/timeline_widget.h"
#include "widgets/vtk_viewport.h"

namespace tvm {

namespace {

constexpr size_t kOutlierRows = 200;

QString qstr(std::string_view text) {
  return QString::fromUtf8(text.data(), static_cast<qsizetype>(text.size()));
}

// The File menu's items before its last separator (the one above Quit).
void addToFileMenu(QMainWindow& window, QAction* action) {
  const QList<QAction*> menus = window.menuBar()->actions();
  QMenu* file = menus.isEmpty() ? nullptr : menus.front()->menu();
  if (!file) return;
  QAction* before = nullptr;
  for (QAction* a : file->actions())
    if (a->isSeparator()) before = a;
  file->insertAction(before, action);
}

}  // namespace

InspectWorkspace::InspectWorkspace(const InspectWorkspaceParts& parts)
    : QObject(&parts.window), parts_(parts), docks_(buildInspectDocks(parts.window)) {
  setObjectName(QStringLiteral("inspectWorkspace"));
  scene_ = std::make_unique<InspectScene>(parts.viewport.renderer(), parts.centers, parts.mesh);
  job_ = new BackgroundJob(this);
  mode_ = new QAction(tr("Inspect"), this);
  mode_->setObjectName(QStringLiteral("inspectMode"));
  mode_->setCheckable(true);
  mode_->setToolTip(
      tr("The QA workspace: centers coloured by a tracking metric, plots, the "
         "worst centers and review notes (the editing docks come back after)"));
  QToolBar* bar = parts.window.addToolBar(tr("Workspace"));
  bar->setObjectName(QStringLiteral("workspace"));
  bar->addAction(mode_);
  export_ = new QAction(tr("Export &QA report…"), this);
  export_->setObjectName(QStringLiteral("exportQaReport"));
  export_->setToolTip(tr("One self-contained HTML file, as `tvm inspect --report` writes"));
  export_->setEnabled(false);
  addToFileMenu(parts.window, export_);
  review_ = new InspectReview(*docks_.review, parts.timeline, parts.edit, this);
  connect(review_, &InspectReview::statusChanged, docks_.controls, &InspectControls::setStatus);
  connectModel();
  connectDocks();
  onSequenceChanged();
  parts.window.installEventFilter(this);
}

bool InspectWorkspace::eventFilter(QObject* watched, QEvent* event) {
  if (watched == &parts_.window && event->type() == QEvent::Close) setActive(false);
  return QObject::eventFilter(watched, event);
}

InspectWorkspace::~InspectWorkspace() {
  job_->abandon();
}

void InspectWorkspace::connectModel() {
  ViewerModel& model = parts_.model;
  connect(&model, &ViewerModel::sequenceChanged, this, &InspectWorkspace::onSequenceChanged);
  connect(&model, &ViewerModel::currentFrameChanged, this, &InspectWorkspace::onFrameChanged);
  // An edit moved the centers: the metrics are of the old ones (their cache key differs).
  connect(&model, &ViewerModel::framesReplaced, this, [this] {
    measured_.reset();
    export_->setEnabled(false);
    if (active_) startMeasuring();
    onFrameChanged();
  });
  connect(&model, &ViewerModel::centersVisibleChanged, this, [this](bool visible) {
    scene_->setActive(active_, visible);
    parts_.viewport.render();
  });
  connect(&parts_.edit, &EditController::selectionChanged, this, [this](int center) {
    if (!active_ || center == selected_) return;
    selected_ = center;
    showSelection();
    parts_.viewport.render();
  });
  connect(job_, &BackgroundJob::progress, docks_.controls, &InspectControls::setProgress);
  connect(job_, &BackgroundJob::finished, this, &InspectWorkspace::onMeasured);
  connect(mode_, &QAction::toggled, this, &InspectWorkspace::setActive);
  connect(export_, &QAction::triggered, this, &InspectWorkspace::chooseReportFile);
}

void InspectWorkspace::connectDocks() {
  InspectControls* c = docks_.controls;
  connect(c, &InspectControls::metricChosen, this, &InspectWorkspace::setMetric);
  connect(c, &InspectControls::coloringEdited, this,
          [this] { setColoring(docks_.controls->coloring()); });
  connect(c, &InspectControls::resetRangeRequested, this,
          [this] { setColoring(defaultColoring(metric_)); });
  connect(c, &InspectControls::cancelRequested, job_, &BackgroundJob::cancel);
  connect(c, &InspectControls::displayEdited, this, [this] {
    showSelection();
    showMeshDistances();
    parts_.viewport.render();
  });
  connect(docks_.frameChart, &FrameMetricsChart::frameClicked, &parts_.model,
          &ViewerModel::setCurrentFrame);
  connect(docks_.outliersView->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& current) {
            if (!current.isValid()) return;
            const WorstCenter& row =
                docks_.outliers->row(docks_.sortedOutliers->mapToSource(current).row());
            showCenter(row.center, row.frame);
          });
  connect(docks_.review, &ReviewPanel::noteActivated, this, [this](int index) {
    const ReviewNote& note = review_->review().notes.at(static_cast<size_t>(index));
    const int frame = note.firstFrame.value_or(parts_.model.currentFrame());
    if (!note.centers.empty()) {
      showCenter(note.centers.front(), frame);
    } else {
      parts_.model.setCurrentFrame(frame);
    }
  });
}

void InspectWorkspace::setActive(bool active) {
  if (active == active_) return;
  active_ = active;
  {
    const QSignalBlocker blocker(mode_);
    mode_->setChecked(active);
  }
  if (active) {
    hiddenDocks_.clear();
    for (QDockWidget* dock : parts_.window.findChildren<QDockWidget*>()) {
      if (dock->isVisible() && !docks_.docks.contains(dock) &&
          dock->objectName() != QStringLiteral("timeline"))
        hiddenDocks_ << dock;
    }
    for (QDockWidget* dock : hiddenDocks_)
      dock->hide();
    docks_.setVisible(true);
  } else {
    docks_.setVisible(false);
    for (QDockWidget* dock : hiddenDocks_)
      dock->show();
    hiddenDocks_.clear();
  }
  scene_->setActive(active, parts_.model.centersVisible());
  if (active && !measured_ && !job_->isRunning()) startMeasuring();
  onFrameChanged();
  parts_.viewport.render();
}

const Review& InspectWorkspace::review() const {
  return review_->review();
}

bool InspectWorkspace::isMeasuring() const {
  return job_->isRunning();
}

void InspectWorkspace::waitForMeasurement() {
  job_->wait();
}

void InspectWorkspace::startMeasuring() {
  const std::shared_ptr<const Sequence> sequence = parts_.model.sequence();
  if (!sequence || !sequence->hasCenters()) {
    docks_.controls->setStatus(sequence ? tr("No centers: track the sequence first "
                                             "(Sequence > Track…).")
                                        : tr("No sequence."));
    return;
  }
  job_->abandon();
  const QString folder = parts_.model.folder();
  InspectCaches caches;
  if (!folder.isEmpty()) {
    caches = {voxelCachePath(folder), metricsCachePath(folder)};
    std::error_code error;
    std::filesystem::create_directories(caches.metrics.parent_path(), error);
  }
  measuring_ = std::make_shared<InspectMeasurement>();
  const std::filesystem::path where = QFile::encodeName(folder).toStdString();
  job_->start([sequence, where, caches, out = measuring_](const Progress& progress) {
    *out = measureForInspect(*sequence, where, caches, progress);
  });
  docks_.controls->setBusy(true);
  docks_.controls->setStatus(tr("Measuring the tracking metrics…"));
}

void InspectWorkspace::onMeasured(bool cancelled, const QString& error) {
  docks_.controls->setBusy(false);
  if (cancelled || !error.isEmpty()) {
    docks_.controls->setStatus(cancelled ? tr("Cancelled: nothing measured.")
                                         : tr("Could not measure: %1").arg(error));
    if (!cancelled) emit measureFailed(error);
    return;
  }
  measured_ = std::move(measuring_);
  const std::vector<CenterMetric> available = measured_->table.available();
  docks_.controls->setMetrics(available);
  if (!measured_->table.has(metric_) && !available.empty()) metric_ = available.front();
  coloring_ = defaultColoring(metric_);
  docks_.controls->setStatus(
      tr("%1 frames × %2 centers, grid %3 (%4)%5.")
          .arg(measured_->table.frames())
          .arg(measured_->table.centers())
          .arg(measured_->voxelizer.resolution)
          .arg(QString::fromStdString(measured_->gridFrom))
          .arg(measured_->metricsFromCache ? tr(", read from the cache") : QString()));
  export_->setEnabled(true);
  showMetric();
  onFrameChanged();
  emit measured();
}

void InspectWorkspace::onSequenceChanged() {
  job_->abandon();
  docks_.controls->setBusy(false);
  measured_.reset();
  export_->setEnabled(false);
  selected_ = -1;
  scene_->clearSelection();
  const Sequence* sequence = parts_.model.sequence().get();
  radius_ = sequence && sequence->hasCenters()
                ? CentersPresenter::suggestedRadius(*sequence->frames.front().centers)
                : 1.0;
  review_->open(parts_.model.folder(), parts_.model.frameCount(),
                sequence ? sequence->centersPerFrame() : 0);
  docks_.frameChart->clear();
  docks_.histogram->setValues({}, 1.0, {});
  docks_.outliers->setRows({}, 1.0);
  if (active_) startMeasuring();
}

void InspectWorkspace::onFrameChanged() {
  docks_.review->setCurrentFrame(parts_.model.currentFrame());
  docks_.frameChart->setCurrentFrame(parts_.model.currentFrame());
  if (!active_) return;
  const Frame* frame = parts_.model.frame();
  scene_->setCenters(frame && frame->centers ? *frame->centers : Points(0, 3), radius_);
  recolor();
  showSelection();
  showMeshDistances();
  parts_.viewport.render();
}

void InspectWorkspace::setMetric(CenterMetric metric) {
  metric_ = metric;
  if (measured_) coloring_ = defaultColoring(metric);
  showMetric();
}

void InspectWorkspace::setColoring(const MetricColoring& coloring) {
  coloring_ = coloring;
  docks_.controls->setColoring(coloring_);
  docks_.histogram->setThreshold(coloring_.threshold);
  showOutliers();
  recolor();
  parts_.viewport.render();
}

MetricColoring InspectWorkspace::defaultColoring(CenterMetric metric) const {
  if (info(metric).unit == MetricUnit::Flag) return {0.0, 1.0, 0.5};
  double top = measured_ ? worstQuantile(measured_->table, metric, 0.95) : 1.0;
  if (top <= 0 && measured_) top = measured_->summary[metric].max;
  if (top <= 0) top = 1.0;
  return {0.0, top, top};
}

std::string InspectWorkspace::colorBarTitle() const {
  const CenterMetricInfo& i = info(metric_);
  // One word a line: the bar is narrow.
  std::string title(i.label);
  std::replace(title.begin(), title.end(), ' ', '\n');
  if (i.unit == MetricUnit::Distance) title += "\n(world units)";
  return title;
}

void InspectWorkspace::showMetric() {
  docks_.controls->setMetric(metric_);
  docks_.controls->setColoring(coloring_);
  if (measured_ && measured_->table.has(metric_)) {
    const QString label = qstr(info(metric_).label);
    docks_.frameChart->setFrames(measured_->frames, metric_);
    std::vector<float> worst;
    for (const WorstCenter& w : centerWorst(measured_->table, metric_))
      worst.push_back(w.magnitude);
    docks_.histogram->setValues(worst, measured_->summary[metric_].max, label);
    docks_.histogram->setThreshold(coloring_.threshold);
  }
  showOutliers();
  recolor();
  parts_.viewport.render();
}

// The metric switch's path: the shown frame's K values into the presenter, nothing else.
void InspectWorkspace::recolor() {
  const int frame = parts_.model.currentFrame();
  const bool fits = measured_ && measured_->table.has(metric_) && frame < measured_->table.frames();
  scene_->setColoring(fits ? measured_->table.frame(metric_, frame) : std::span<const float>{},
                      coloring_, colorBarTitle());
}

void InspectWorkspace::showOutliers() {
  if (!measured_ || !measured_->table.has(metric_)) {
    docks_.outliers->setRows({}, 1.0);
    return;
  }
  docks_.outliers->setRows(worstCenters(measured_->table, metric_, kOutlierRows,
                                        static_cast<float>(coloring_.threshold)),
                           1.0);
}

void InspectWorkspace::showCenter(int center, int frame) {
  const Sequence* sequence = parts_.model.sequence().get();
  if (!sequence || !sequence->hasCenters() || center < 0 || center >= sequence->centersPerFrame())
    return;
  selected_ = center;
  parts_.edit.setSelectedCenter(center);
  parts_.model.setCurrentFrame(frame);
  const Points& centers = *parts_.model.frame()->centers;
  const Eigen::Vector3d at = centers.row(center).transpose().cast<double>();
  const double spacing =
      measured_ && measured_->table.meanSpacing > 0 ? measured_->table.meanSpacing : 4.0 * radius_;
  const double reach = 4.0 * spacing;  // its neighbourhood in view
  const double bounds[6] = {at.x() - reach, at.x() + reach, at.y() - reach,
                            at.y() + reach, at.z() - reach, at.z() + reach};
  parts_.viewport.resetCamera(bounds);
  showSelection();
  parts_.viewport.render();
}

void InspectWorkspace::showSelection() {
  const Sequence* sequence = parts_.model.sequence().get();
  if (!active_ || selected_ < 0 || !sequence || !sequence->hasCenters()) {
    scene_->clearSelection();
    return;
  }
  const InspectControls& c = *docks_.controls;
  scene_->showSelection(*sequence, parts_.model.currentFrame(), selected_, measured_.get(),
                        {c.showsTrail(), c.trailHalfWindow(), c.showsCell()});
}

void InspectWorkspace::showMeshDistances() {
  const bool on = active_ && docks_.controls->colorsMeshByDistance();
  scene_->showMeshDistances(on ? parts_.model.frame() : nullptr);
}

void InspectWorkspace::exportReport(const std::filesystem::path& out) const {
  const Sequence* sequence = parts_.model.sequence().get();
  if (!measured_ || !sequence) throw Error("export: " + out.string() + ": nothing measured yet");
  QaExportRequest request;
  request.folder = QDir(parts_.model.folder()).absolutePath().toStdString();
  request.metric = metric_;
  request.threshold = coloring_.threshold;
  exportQaReport(out, *sequence, *measured_, review_->review(), request);
}

void InspectWorkspace::chooseReportFile() {
  const QString name = QFileDialog::getSaveFileName(
      &parts_.window, tr("Export QA report"), QDir::homePath() + QStringLiteral("/qa-report.html"),
      tr("HTML (*.html)"));
  if (name.isEmpty()) return;
  try {
    exportReport(QFile::encodeName(name).toStdString());
    docks_.controls->setStatus(tr("Report written to %1").arg(QDir::toNativeSeparators(name)));
  } catch (const Error& e) {
    QMessageBox::warning(&parts_.window, tr("Export QA report"), QString::fromUtf8(e.what()));
  }
}

}  // namespace tvm
