#include "app/gui/edit_controller.h"

#include <QFile>
#include <algorithm>
#include <chrono>

#include "app/gui/background_job.h"
#include "app/gui/document_preparation.h"
#include "app/gui/viewer_model.h"
#include "pipeline/edit/affinity.h"
#include "pipeline/edit/falloff.h"

namespace tvm {

namespace {

RotateAbout rotationAbout(int pivot, const Eigen::Vector3f& axis, float angle) {
  RotateAbout op;
  op.axis = axis;
  op.angle = angle;
  op.pivotCenter = pivot;
  return op;
}

bool sameBinding(const BindingSettings& a, const BindingSettings& b) {
  return a.weights == b.weights && a.neighbors == b.neighbors;
}

}  // namespace

EditController::EditController(ViewerModel& model, QObject* parent)
    : QObject(parent),
      model_(model),
      worker_(new BackgroundJob(this)),
      binder_(new BackgroundJob(this)),
      bindAheadBudget_(defaultBindAheadBudget()) {
  connect(&model_, &ViewerModel::sequenceChanged, this, &EditController::onSequenceChanged);
  // The preview belongs to the dragged frame: stepping away ends the drag.
  connect(&model_, &ViewerModel::currentFrameChanged, this, [this](int frame) {
    if (isDragging() && frame != document_->dragStroke().frame) cancelDrag();
  });
  connect(worker_, &BackgroundJob::progress, this, &EditController::jobProgress);
  connect(worker_, &BackgroundJob::finished, this, &EditController::onJobFinished);
  connect(binder_, &BackgroundJob::finished, this, [this](bool cancelled, const QString& error) {
    if (!cancelled && error.isEmpty()) emit bindingFinished();
  });
  onSequenceChanged();
}

EditController::~EditController() {
  // The workers may be using the document: stop them before it goes, without delivering
  // their outcome (the model may be gone already).
  worker_->disconnect(this);
  binder_->disconnect(this);
  stopWorkers();
}

void EditController::stopWorkers() {
  binder_->abandon();
  worker_->abandon();
}

void EditController::onSequenceChanged() {
  const bool couldEdit = canEdit();
  const bool wasBusy = isBusy();
  stopWorkers();
  job_ = Job::None;
  document_.reset();
  preparing_.reset();
  shown_ = ShownFrames();
  hovered_ = -1;
  if (wasBusy) emit busyChanged(false);
  const std::shared_ptr<const Sequence> sequence = model_.sequence();
  if (sequence && sequence->hasCenters() && !sequence->frames.empty()) {
    // The session copies the sequence, and the viewer gets its own copy to update in
    // place after edits: both are made on the worker, not on the GUI thread.
    auto prepared = std::make_shared<PreparedDocument>();
    preparing_ = prepared;
    setJob(Job::Prepare);
    SessionSettings settings;
    settings.binding = brush_.surface;
    const std::filesystem::path folder = QFile::encodeName(model_.folder()).toStdString();
    worker_->start([prepared, sequence, settings, folder](const Progress& progress) {
      prepareDocument(*prepared, *sequence, settings, folder, progress);
    });
  }
  emit sessionChanged();
  emit brushChanged();
  emit hoverChanged(-1);
  emit selectionChanged(-1);
  emit historyChanged();
  emit editedFramesChanged();
  emit dirtyChanged(false);
  if (couldEdit != canEdit()) emit editingEnabledChanged(canEdit());
}

void EditController::rebuildSession() {
  stopWorkers();
  auto prepared = std::make_shared<PreparedDocument>();
  preparing_ = prepared;
  setJob(Job::Prepare);
  SessionSettings settings = document_->session().settings();
  settings.binding = brush_.surface;
  const EditSession* old = &document_->session();
  worker_->start([prepared, old, settings](const Progress& progress) {
    report(progress, 0.0, "preparing the editing session");
    prepared->session = std::make_unique<EditSession>(Sequence(old->original()), settings);
  });
}

void EditController::onPrepared() {
  const std::shared_ptr<PreparedDocument> prepared = std::move(preparing_);
  if (!prepared) return;
  const bool couldEdit = canEdit();
  if (prepared->session) {
    // New surface settings: the same sequence, the brush, mask and its steps kept.
    document_->replaceSession(std::move(prepared->session));
  } else {
    if (!prepared->document || !prepared->shown) return;
    document_ = std::move(prepared->document);
    shown_ = ShownFrames(std::move(prepared->shown));
    if (prepared->spacing > 0.0)
      brush_.brush.falloff.radius = defaultBrushRadius(prepared->spacing);
    // The viewer shows the copy from now on, so the loaded sequence is not kept a third time.
    model_.replaceFrames(shown_.sequence());
  }
  startBinding();
  emit sessionChanged();
  emit brushChanged();
  emit maskChanged();
  emit historyChanged();
  emit editedFramesChanged();
  if (!document_->openedLogProblem().empty())
    emit errorOccurred(tr("The history of this folder cannot be shown: %1")
                           .arg(QString::fromStdString(document_->openedLogProblem())));
  if (couldEdit != canEdit()) emit editingEnabledChanged(canEdit());
}

void EditController::startBinding() {
  // Every frame's binding, so the first commit does not pay for it; edits go on meanwhile.
  const EditSession* session = &document_->session();
  bindsAhead_ = bindsAheadWithin(*session, bindAheadBudget_);
  if (!bindsAhead_) return;
  binder_->start([session](const Progress& progress) { session->bindAll(progress); });
}

bool EditController::isBinding() const {
  return binder_->isRunning();
}

void EditController::waitUntilPrepared() {
  if (job_ == Job::Prepare) worker_->wait();
  binder_->wait();
}

void EditController::setPlaying(bool playing) {
  if (playing == playing_) return;
  const bool couldEdit = canEdit();
  playing_ = playing;
  if (couldEdit != canEdit()) emit editingEnabledChanged(canEdit());
}

void EditController::setJob(Job job) {
  const bool couldEdit = canEdit();
  const bool wasBusy = isBusy();
  if (job != Job::None) jobClock_.start();
  job_ = job;
  if (wasBusy != isBusy()) emit busyChanged(isBusy());
  if (couldEdit != canEdit()) emit editingEnabledChanged(canEdit());
}

BrushSettings EditController::brushSettings() const {
  BrushSettings settings = brush_;
  settings.brush = withMask(settings.brush, document_ ? document_->mask() : PaintMask{});
  return settings;
}

void EditController::setBrushSettings(const BrushSettings& settings) {
  const bool rebind =
      document_ && !sameBinding(settings.surface, document_->session().settings().binding);
  brush_ = settings;
  brush_.brush = withMask(brush_.brush, {});
  // The binding is the session's: while nothing is edited it is rebuilt at once (on the
  // worker, as after a load); with edits the new settings wait for the next document.
  if (rebind && canEdit() && !hasEdits()) {
    rebuildSession();
    emit brushChanged();
    return;
  }
  // Otherwise the session keeps its binding (the edits were made with it): the brush says so,
  // rather than showing settings that are not used.
  if (rebind) brush_.surface = document_->session().settings().binding;
  emit brushChanged();
}

void EditController::setTool(EditTool tool) {
  if (tool == tool_) return;
  if (isDragging()) cancelDrag();
  tool_ = tool;
  emit toolChanged(tool);
}

void EditController::setHoveredCenter(int center) {
  if (!document_ || center >= document_->session().centerCount()) center = -1;
  if (center == hovered_) return;
  hovered_ = center;
  emit hoverChanged(center);
}

void EditController::setSelectedCenter(int center) {
  if (!document_ || isBusy()) return;
  const int before = document_->selected();
  document_->select(center);
  if (document_->selected() != before) emit selectionChanged(document_->selected());
}

std::vector<float> EditController::falloffWeights(int frame, int effector) const {
  std::vector<float> weights;
  const Sequence* shown = model_.sequence().get();
  if (!document_ || !shown || frame < 0 || frame >= shown->frameCount()) return weights;
  const Frame& f = shown->frames[static_cast<size_t>(frame)];
  if (!f.centers || effector < 0 || effector >= f.centers->rows()) return weights;
  const bool previewed = isDragging() && frame == document_->dragStroke().frame;
  const Points& centers = previewed ? document_->previewCenters() : *f.centers;
  const Eigen::Vector3f origin = centers.row(effector).transpose();
  // The trajectory affinity is thread-safe and cached, so it can be read during a commit;
  // the mask is read only when no job runs (the worker may be changing the history).
  const Brush brush = isBusy() ? brush_.brush : withMask(brush_.brush, document_->mask());
  const std::span<const float> affinity =
      brush.affinityAware ? document_->session().affinity(effector) : std::span<const float>();
  spreadWeights(centers, std::span<const Eigen::Vector3f>(&origin, 1), brush, affinity, weights);
  return weights;
}

Stroke EditController::strokeOf(Operation operation) const {
  return document_->strokeOf(model_.currentFrame(), std::move(operation), brush_.brush,
                             brush_.carry);
}

bool EditController::beginDrag(int center) {
  // The paint tool edits the document's mask (mask_painter.h), not the centers.
  if (tool_ == EditTool::Paint || !canEdit() || isPainting() || center < 0 ||
      center >= document_->session().centerCount())
    return false;
  Operation operation;
  switch (tool_) {
    case EditTool::Move:
      operation = TranslateCenter{center, Eigen::Vector3f::Zero()};
      break;
    case EditTool::Rotate:
      operation = rotationAbout(center, Eigen::Vector3f::UnitZ(), 0.0f);
      break;
    case EditTool::Scale:
      operation = ScaleAbout{center, 1.0f};
      break;
    case EditTool::Paint:
      break;
  }
  return startDrag(center, std::move(operation));
}

bool EditController::beginGrab(int center) {
  if (!canEdit() || isPainting() || center < 0 || center >= document_->session().centerCount())
    return false;
  RigidEffector still;
  still.center = center;
  return startDrag(center, still);
}

bool EditController::startDrag(int center, Operation operation) {
  setSelectedCenter(center);
  try {
    return document_->beginDrag(strokeOf(std::move(operation)));
  } catch (const std::exception& error) {
    emit errorOccurred(QString::fromUtf8(error.what()));
    return false;
  }
}

void EditController::dragRigid(const RigidEffector& motion) {
  if (isDragging() && std::holds_alternative<RigidEffector>(document_->dragStroke().operation))
    updateDrag(motion);
}

int EditController::dragCenter() const {
  if (!isDragging()) return -1;
  return std::visit(
      [](const auto& op) -> int {
        using T = std::decay_t<decltype(op)>;
        if constexpr (std::is_same_v<T, TranslateCenter> || std::is_same_v<T, ScaleAbout> ||
                      std::is_same_v<T, RigidEffector>)
          return op.center;
        else if constexpr (std::is_same_v<T, RotateAbout>)
          return op.pivotCenter;
        else
          return op.centers.empty() ? -1 : op.centers.front();
      },
      document_->dragStroke().operation);
}

Eigen::Vector3f EditController::dragTranslation() const {
  if (!isDragging()) return Eigen::Vector3f::Zero();
  const auto* move = std::get_if<TranslateCenter>(&document_->dragStroke().operation);
  return move ? move->translation : Eigen::Vector3f::Zero();
}

void EditController::updateDrag(Operation operation) {
  if (!isDragging() || isBusy()) return;
  try {
    document_->updateDrag(std::move(operation));
  } catch (const std::exception& error) {
    emit dragEnded();
    emit errorOccurred(QString::fromUtf8(error.what()));
    return;
  }
  emit previewChanged();
}

void EditController::dragTo(const Eigen::Vector3f& translation) {
  if (!isDragging() || tool_ != EditTool::Move) return;
  updateDrag(TranslateCenter{dragCenter(), translation});
}

void EditController::dragRotate(const Eigen::Vector3f& axis, float angle) {
  if (!isDragging() || tool_ != EditTool::Rotate) return;
  updateDrag(rotationAbout(dragCenter(), axis, angle));
}

void EditController::dragScale(float factor) {
  if (!isDragging() || tool_ != EditTool::Scale) return;
  updateDrag(ScaleAbout{dragCenter(), factor});
}

void EditController::endDrag() {
  if (isPainting()) {
    document_->endPaintDrag();
    emit historyChanged();  // the row's final count, and undo is possible again
  }
  if (!isDragging()) return;
  const std::optional<Stroke> stroke = document_->endDrag();
  emit dragEnded();
  if (!stroke || !commit(*stroke)) showSessionFrames();
}

void EditController::cancelDrag() {
  if (!isDragging()) return;
  document_->cancelDrag();
  emit dragEnded();
  showSessionFrames();
}

bool EditController::commit(const Stroke& stroke) {
  if (!canEdit() || isDragging() || isPainting()) return false;
  EditDocument* document = document_.get();
  setJob(Job::Commit);
  worker_->start(
      [document, stroke](const Progress& progress) { document->commit(stroke, progress); });
  return true;
}

bool EditController::recover(const EditLog& log) {
  if (!canEdit() || log.strokes.empty()) return false;
  EditDocument* document = document_.get();
  setJob(Job::Recover);
  auto replayed = std::make_shared<int>(0);
  replayed_ = replayed;
  worker_->start([document, log, replayed](const Progress& progress) {
    document->replay(log, progress, replayed.get());
  });
  return true;
}

void EditController::cancelJob() {
  worker_->cancel();
}

void EditController::waitForJob() {
  worker_->wait();
}

void EditController::onJobFinished(bool cancelled, const QString& error) {
  const Job job = job_;
  lastJobSeconds_ = jobClock_.nsecsElapsed() / 1e9;
  setJob(Job::None);
  if (job == Job::Prepare) {
    if (!error.isEmpty()) {
      preparing_.reset();
      emit errorOccurred(error);
      return;
    }
    if (!cancelled) onPrepared();
  } else if (job == Job::Commit) {
    if (cancelled || !error.isEmpty()) {
      showSessionFrames();  // drop the preview: the state is as it was
      if (cancelled) emit commitCancelled();
      if (!error.isEmpty()) emit errorOccurred(error);
      return;
    }
    showSessionFrames();
    emit historyChanged();
    emit dirtyChanged(isDirty());
    emit committed();
  } else if (job == Job::Recover) {
    // A replay commits stroke by stroke: whatever it got through before a cancel or an
    // error stays, one undo step each.
    showSessionFrames();
    emit historyChanged();
    emit dirtyChanged(isDirty());
    if (!error.isEmpty()) emit errorOccurred(error);
    emit recovered(replayed_ ? *replayed_ : 0);
  } else if (job == Job::Save) {
    if (cancelled) return;
    if (!error.isEmpty()) {
      emit errorOccurred(error);
      return;
    }
    emit dirtyChanged(isDirty());
    emit saved(QString::fromStdString(saving_.string()));
  }
}

void EditController::showSessionFrames() {
  if (!document_ || shown_.empty()) return;
  QElapsedTimer clock;
  clock.start();
  lastFramesUpdated_ = shown_.update(document_->session());
  model_.replaceFrames(shown_.sequence());
  emit editedFramesChanged();
  lastShowSeconds_ = clock.nsecsElapsed() / 1e9;
}

void EditController::afterHistoryMove(bool wasDirty, const PaintMask& maskBefore) {
  showSessionFrames();
  if (!(document_->mask() == maskBefore)) {
    emit brushChanged();
    emit maskChanged();
  }
  emit historyChanged();
  if (wasDirty != isDirty()) emit dirtyChanged(isDirty());
}

bool EditController::canUndo() const {
  return document_ && !isBusy() && document_->canUndo();
}

bool EditController::canRedo() const {
  return document_ && !isBusy() && document_->canRedo();
}

void EditController::undo() {
  goToState(doneCount() - 1);
}

void EditController::redo() {
  goToState(doneCount() + 1);
}

void EditController::goToState(int done) {
  if (!document_ || isBusy()) return;
  const bool wasDirty = isDirty();
  const PaintMask maskBefore = document_->mask();
  const int before = doneCount();
  if (document_->goTo(done)) {
    afterHistoryMove(wasDirty, maskBefore);
    emit historyMoved(doneCount() < before, doneCount());
  } else {
    emit historyChanged();  // the dock asked for a state it cannot reach: show the real one
  }
}

bool EditController::paintMask(Mask mask, const QString& label, bool drag) {
  // Like an edit: not while a job holds the document or the sequence plays.
  if (!canEdit() || isDragging()) return false;
  try {
    if (drag) {
      if (!isPainting()) {
        document_->beginPaintDrag(label.toStdString());
        emit historyChanged();  // undo is off until the drag ends
      }
      if (mask == document_->mask()) return true;
      document_->paintDrag(std::move(mask));
    } else if (!document_->changeMask(std::move(mask), label.toStdString())) {
      return true;  // nothing new to undo
    } else {
      emit historyChanged();
    }
  } catch (const std::exception& error) {
    emit errorOccurred(QString::fromUtf8(error.what()));
    return false;
  }
  emit brushChanged();
  emit maskChanged();
  return true;
}

void EditController::restoreMask(Mask mask) {
  if (!document_ || isBusy()) return;
  try {
    document_->restoreMask(std::move(mask));
  } catch (const std::exception& error) {
    emit errorOccurred(QString::fromUtf8(error.what()));
    return;
  }
  emit brushChanged();
  emit maskChanged();
}

QStringList EditController::historyTexts() const {
  QStringList lines;
  if (!document_ || isBusy()) return lines;
  for (const HistoryRow& row : document_->rows())
    lines << QString::fromStdString(row.text);
  return lines;
}

std::filesystem::path EditController::defaultSaveTarget() const {
  if (!document_) return {};
  return document_->defaultSaveTarget(std::chrono::system_clock::now());
}

std::filesystem::path EditController::lastSaved() const {
  return document_ ? document_->lastSaved() : std::filesystem::path();
}

CommitTimings EditController::lastCommitTimings() const {
  return document_ ? document_->session().lastCommitTimings() : CommitTimings{};
}

QString EditController::commitReport() const {
  const CommitTimings t = lastCommitTimings();
  auto ms = [](double seconds) { return QString::number(seconds * 1e3, 'f', 1); };
  return tr("Edit applied in %1 s: carry %2 ms, spread %3 ms, surface %4 ms; "
            "shown in %5 ms (%6 frames updated).")
      .arg(lastJobSeconds_, 0, 'f', 2)
      .arg(ms(t.carry), ms(t.spread), ms(t.surface), ms(lastShowSeconds_))
      .arg(lastFramesUpdated_);
}

QString EditController::jobLabel() const {
  switch (job_) {
    case Job::Prepare:
      return tr("Preparing");
    case Job::Commit:
      return tr("Editing");
    case Job::Save:
      return tr("Saving");
    case Job::Recover:
      return tr("Recovering");
    case Job::None:
      break;
  }
  return {};
}

bool EditController::startSave(const std::filesystem::path& target) {
  if (!document_ || isBusy() || isDragging() || isPainting()) return false;
  saving_ = target;
  EditDocument* document = document_.get();
  setJob(Job::Save);
  worker_->start(
      [document, target](const Progress& progress) { document->save(target, progress); });
  return true;
}

}  // namespace tvm
