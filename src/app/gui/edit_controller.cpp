#include "app/gui/edit_controller.h"

#include <QElapsedTimer>
#include <QFile>

#include "app/gui/document_preparation.h"
#include "app/gui/edit_input.h"
#include "app/gui/viewer_model.h"
#include "pipeline/edit/affinity.h"
#include "pipeline/edit/falloff.h"

namespace tvm {

namespace {

bool sameBinding(const BindingSettings& a, const BindingSettings& b) {
  return a.weights == b.weights && a.neighbors == b.neighbors;
}

}  // namespace

EditController::EditController(ViewerModel& model, QObject* parent)
    : QObject(parent),
      model_(model),
      jobs_(new EditJobs(this)),
      input_(new EditInput(*this, model, this)) {
  connect(&model_, &ViewerModel::sequenceChanged, this, &EditController::onSequenceChanged);
  connect(jobs_, &EditJobs::busyChanged, this, &EditController::updateEditingEnabled);
  connect(jobs_, &EditJobs::finished, this, &EditController::onJobFinished);
  connect(input_, &EditInput::previewDropped, this, &EditController::showSessionFrames);
  connect(input_, &EditInput::paintingChanged, this, &EditController::historyChanged);
  connect(input_, &EditInput::maskPainted, this, [this] {
    emit brushChanged();
    emit maskChanged();
  });
  connect(input_, &EditInput::errorOccurred, this, &EditController::errorOccurred);
  onSequenceChanged();
}

EditController::~EditController() {
  // The workers may be using the document: stop them before it goes, saying nothing (the
  // window may be half gone).
  jobs_->blockSignals(true);
  jobs_->abandon();
}

void EditController::updateEditingEnabled() {
  if (canEdit() == editingEnabled_) return;
  editingEnabled_ = canEdit();
  emit editingEnabledChanged(editingEnabled_);
}

void EditController::onSequenceChanged() {
  // Editing is off from here on; the workers may still use the old document until stopped.
  input_->setDocument(nullptr);
  const std::unique_ptr<EditDocument> old = std::move(document_);
  jobs_->abandon();
  preparing_.reset();
  shown_ = ShownFrames();
  const std::shared_ptr<const Sequence> sequence = model_.sequence();
  if (sequence && sequence->hasCenters() && !sequence->frames.empty()) {
    // The session copies the sequence, and the viewer gets its own copy to update in
    // place after edits: both are made on the worker, not on the GUI thread.
    auto prepared = std::make_shared<PreparedDocument>();
    preparing_ = prepared;
    SessionSettings settings;
    settings.binding = brush_.surface;
    const std::filesystem::path folder = QFile::encodeName(model_.folder()).toStdString();
    jobs_->start(EditJobs::Job::Prepare,
                 [prepared, sequence, settings, folder](const Progress& progress) {
                   prepareDocument(*prepared, *sequence, settings, folder, progress);
                 });
  }
  emit sessionChanged();
  emit brushChanged();
  emit selectionChanged(-1);
  emit historyChanged();
  emit editedFramesChanged();
  emit dirtyChanged(false);
  updateEditingEnabled();
}

void EditController::rebuildSession() {
  jobs_->abandon();
  auto prepared = std::make_shared<PreparedDocument>();
  preparing_ = prepared;
  SessionSettings settings = document_->session().settings();
  settings.binding = brush_.surface;
  const EditSession* old = &document_->session();
  jobs_->start(EditJobs::Job::Prepare, [prepared, old, settings](const Progress& progress) {
    report(progress, 0.0, "preparing the editing session");
    prepared->session = std::make_unique<EditSession>(Sequence(old->original()), settings);
  });
}

void EditController::onPrepared() {
  const std::shared_ptr<PreparedDocument> prepared = std::move(preparing_);
  if (!prepared) return;
  if (prepared->session) {
    // New surface settings: the same sequence, the brush, mask and its steps kept.
    document_->replaceSession(std::move(prepared->session));
  } else {
    if (!prepared->document || !prepared->shown) return;
    document_ = std::move(prepared->document);
    input_->setDocument(document_.get());
    shown_ = ShownFrames(std::move(prepared->shown));
    if (prepared->spacing > 0.0)
      brush_.brush.falloff.radius = defaultBrushRadius(prepared->spacing);
    // The viewer shows the copy from now on, so the loaded sequence is not kept a third time.
    model_.replaceFrames(shown_.sequence());
  }
  jobs_->bindAhead(document_->session());
  emit sessionChanged();
  emit brushChanged();
  emit maskChanged();
  emit historyChanged();
  emit editedFramesChanged();
  if (!document_->openedLogProblem().empty())
    emit errorOccurred(tr("The history of this folder cannot be shown: %1")
                           .arg(QString::fromStdString(document_->openedLogProblem())));
  updateEditingEnabled();
}

void EditController::setPlaying(bool playing) {
  playing_ = playing;
  updateEditingEnabled();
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
  if (rebind && canEdit() && !document_->hasEdits()) {
    rebuildSession();
    emit brushChanged();
    return;
  }
  // Otherwise the session keeps its binding (the edits were made with it): the brush says so,
  // rather than showing settings that are not used.
  if (rebind) brush_.surface = document_->session().settings().binding;
  emit brushChanged();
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
  const bool previewed = input_->isDragging() && frame == document_->dragStroke().frame;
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

bool EditController::commit(const Stroke& stroke) {
  if (!canEdit() || input_->isDragging() || input_->isPainting()) return false;
  EditDocument* document = document_.get();
  return jobs_->start(EditJobs::Job::Commit, [document, stroke](const Progress& progress) {
    document->commit(stroke, progress);
  });
}

bool EditController::recover(const EditLog& log) {
  if (!canEdit() || log.strokes.empty()) return false;
  EditDocument* document = document_.get();
  auto replayed = std::make_shared<int>(0);
  replayed_ = replayed;
  return jobs_->start(EditJobs::Job::Recover, [document, log, replayed](const Progress& progress) {
    document->replay(log, progress, replayed.get());
  });
}

bool EditController::startSave(const std::filesystem::path& target) {
  if (!document_ || isBusy() || input_->isDragging() || input_->isPainting()) return false;
  saving_ = target;
  EditDocument* document = document_.get();
  return jobs_->start(EditJobs::Job::Save, [document, target](const Progress& progress) {
    document->save(target, progress);
  });
}

void EditController::onJobFinished(EditJobs::Job job, bool cancelled, const QString& error) {
  switch (job) {
    case EditJobs::Job::Prepare:
      if (!error.isEmpty()) {
        preparing_.reset();
        emit errorOccurred(error);
      } else if (!cancelled) {
        onPrepared();
      }
      break;
    case EditJobs::Job::Commit:
      onCommitted(cancelled, error);
      break;
    case EditJobs::Job::Recover:
      // A replay commits stroke by stroke: whatever it got through before a cancel or an
      // error stays, one undo step each.
      showSessionFrames();
      emit historyChanged();
      emit dirtyChanged(isDirty());
      if (!error.isEmpty()) emit errorOccurred(error);
      emit recovered(replayed_ ? *replayed_ : 0);
      break;
    case EditJobs::Job::Save:
      if (cancelled) break;
      if (!error.isEmpty()) {
        emit errorOccurred(error);
        break;
      }
      emit dirtyChanged(isDirty());
      emit saved(QString::fromStdString(saving_.string()));
      break;
    case EditJobs::Job::None:
      break;
  }
}

void EditController::onCommitted(bool cancelled, const QString& error) {
  showSessionFrames();  // the edit, or without one the frames from before the preview
  if (cancelled || !error.isEmpty()) {
    if (cancelled) emit commitCancelled();
    if (!error.isEmpty()) emit errorOccurred(error);
    return;
  }
  emit historyChanged();
  emit dirtyChanged(isDirty());
  emit committed();
}

void EditController::showSessionFrames() {
  if (!document_ || shown_.empty()) return;
  QElapsedTimer clock;
  clock.start();
  shown_.update(document_->session());
  model_.replaceFrames(shown_.sequence());
  emit editedFramesChanged();
  shown_.setLastShowSeconds(clock.nsecsElapsed() / 1e9);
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
  if (document_) goToState(document_->appliedRows() - 1);
}

void EditController::redo() {
  if (document_) goToState(document_->appliedRows() + 1);
}

void EditController::goToState(int applied) {
  if (!document_ || isBusy()) return;
  const bool wasDirty = isDirty();
  const PaintMask maskBefore = document_->mask();
  const int before = document_->appliedRows();
  if (document_->goTo(applied)) {
    afterHistoryMove(wasDirty, maskBefore);
    emit historyMoved(document_->appliedRows() < before, document_->appliedRows());
  } else {
    emit historyChanged();  // the dock asked for a state it cannot reach: show the real one
  }
}

HistoryRows EditController::history() const {
  HistoryRows history;
  if (!document_ || isBusy()) return history;
  for (const HistoryRow& row : document_->rows())
    history.texts << QString::fromStdString(row.text);
  history.applied = document_->appliedRows();
  history.fixed = document_->fixedRows();
  return history;
}

bool EditController::changeMask(PaintMask mask, const QString& label) {
  // Like an edit: not while a job holds the document or the sequence plays.
  if (!canEdit() || input_->isDragging()) return false;
  try {
    if (!document_->changeMask(std::move(mask), label.toStdString()))
      return true;  // nothing new to undo
  } catch (const std::exception& error) {
    emit errorOccurred(QString::fromUtf8(error.what()));
    return false;
  }
  emit historyChanged();
  emit brushChanged();
  emit maskChanged();
  return true;
}

void EditController::restoreMask(PaintMask mask) {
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

}  // namespace tvm
