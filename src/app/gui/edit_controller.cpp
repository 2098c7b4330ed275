#include "app/gui/edit_controller.h"

#include <QFile>
#include <algorithm>
#include <chrono>
#include <exception>

#include "app/gui/background_job.h"
#include "app/gui/viewer_model.h"
#include "pipeline/edit/falloff.h"
#include "pipeline/edit/time_window.h"
#include "pipeline/formats/sequence_writer.h"

namespace tvm {

namespace {

QString text(std::string_view s) {
  return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

// A brush radius that suits the sequence whatever its units: a tenth of the first frame's
// bounding-box diagonal.
double defaultRadius(const Sequence& sequence) {
  const Points& v = sequence.frames.front().vertices;
  if (v.rows() == 0) return 1.0;
  const double diagonal = (v.colwise().maxCoeff() - v.colwise().minCoeff()).norm();
  return diagonal > 0.0 ? 0.1 * diagonal : 1.0;
}

}  // namespace

EditController::EditController(ViewerModel& model, QObject* parent)
    : QObject(parent), model_(model), worker_(new BackgroundJob(this)) {
  connect(&model_, &ViewerModel::sequenceChanged, this, &EditController::onSequenceChanged);
  // The preview belongs to the dragged frame: stepping away ends the drag.
  connect(&model_, &ViewerModel::currentFrameChanged, this, [this](int frame) {
    if (dragging_ && frame != dragFrame_) cancelDrag();
  });
  connect(worker_, &BackgroundJob::progress, this, &EditController::jobProgress);
  connect(worker_, &BackgroundJob::finished, this, &EditController::onJobFinished);
  onSequenceChanged();
}

EditController::~EditController() {
  // The worker may be using the session: stop it before the session goes, without
  // delivering its outcome (the model may be gone already).
  worker_->disconnect(this);
  worker_->cancel();
  worker_->wait();
}

void EditController::onSequenceChanged() {
  if (isBusy()) {
    worker_->cancel();
    worker_->wait();
  }
  const bool couldEdit = canEdit();
  session_.reset();
  shown_.reset();
  editedFrames_.clear();
  dragging_ = false;
  hovered_ = selected_ = -1;
  redoStrokes_.clear();
  doneIds_.clear();
  redoIds_.clear();
  savedId_ = 0;
  lastSaved_.clear();
  const std::shared_ptr<const Sequence>& sequence = model_.sequence();
  if (sequence && sequence->hasCenters() && !sequence->frames.empty()) {
    try {
      session_ = std::make_unique<EditSession>(Sequence(*sequence));
      brush_.brush.falloff.radius = defaultRadius(*sequence);
    } catch (const std::exception& error) {
      emit errorOccurred(QString::fromUtf8(error.what()));
    }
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

void EditController::setBrushSettings(const BrushSettings& settings) {
  brush_ = settings;
  emit brushChanged();
}

void EditController::setHoveredCenter(int center) {
  if (!session_ || center >= session_->centerCount()) center = -1;
  if (center == hovered_) return;
  hovered_ = center;
  emit hoverChanged(center);
}

void EditController::setSelectedCenter(int center) {
  if (!session_ || center >= session_->centerCount()) center = -1;
  if (center == selected_) return;
  selected_ = center;
  emit selectionChanged(center);
}

std::vector<float> EditController::falloffWeights(int frame, int effector) const {
  std::vector<float> weights;
  const Sequence* shown = model_.sequence().get();
  if (!session_ || !shown || frame < 0 || frame >= shown->frameCount()) return weights;
  const Frame& f = shown->frames[static_cast<size_t>(frame)];
  if (!f.centers || effector < 0 || effector >= f.centers->rows()) return weights;
  const Points& centers = dragging_ && frame == dragFrame_ ? previewCenters_ : *f.centers;
  const Eigen::Vector3f origin = centers.row(effector).transpose();
  // The trajectory affinity is thread-safe and cached, so it can be read during a commit.
  const std::span<const float> affinity =
      brush_.brush.affinityAware ? session_->affinity(effector) : std::span<const float>();
  spreadWeights(centers, std::span<const Eigen::Vector3f>(&origin, 1), brush_.brush, affinity,
                weights);
  return weights;
}

Stroke EditController::dragStroke() const {
  Stroke stroke;
  stroke.frame = dragFrame_;
  stroke.operation = TranslateCenter{dragCenter_, dragTranslation_};
  stroke.brush = brush_.brush;
  stroke.carry = brush_.carry;
  return stroke;
}

bool EditController::beginDrag(int center) {
  if (!canEdit() || center < 0 || center >= session_->centerCount()) return false;
  setSelectedCenter(center);
  dragging_ = true;
  dragCenter_ = center;
  dragFrame_ = model_.currentFrame();
  dragTranslation_.setZero();
  previewVertices_ = session_->vertices(dragFrame_);
  previewCenters_ = session_->centers(dragFrame_);
  // The frame's binding is built on first use; build it now rather than on the first move.
  session_->binding(dragFrame_);
  return true;
}

void EditController::dragTo(const Eigen::Vector3f& translation) {
  if (!dragging_ || isBusy()) return;
  dragTranslation_ = translation;
  const Stroke stroke = dragStroke();
  try {
    previewVertices_ = session_->preview(dragFrame_, stroke);
  } catch (const std::exception& error) {
    dragging_ = false;
    emit errorOccurred(QString::fromUtf8(error.what()));
    return;
  }
  // The centers as the commit will place them in this frame: spread around the effector
  // (the carry is the identity in the edited frame).
  const Points current = session_->centers(dragFrame_);
  const Eigen::Vector3f origin = current.row(dragCenter_).transpose();
  std::vector<float> weights;
  const std::span<const float> affinity =
      stroke.brush.affinityAware ? session_->affinity(dragCenter_) : std::span<const float>();
  spreadWeights(current, std::span<const Eigen::Vector3f>(&origin, 1), stroke.brush, affinity,
                weights);
  previewCenters_ = current;
  for (Eigen::Index j = 0; j < current.rows(); ++j)
    if (weights[j] != 0.0f) previewCenters_.row(j) += weights[j] * translation.transpose();
  emit previewChanged();
}

void EditController::endDrag() {
  if (!dragging_) return;
  const Stroke stroke = dragStroke();
  const bool moved = !dragTranslation_.isZero(0.0f);
  dragging_ = false;
  emit dragEnded();
  if (!moved) {
    showSessionFrames();
    return;
  }
  if (!commit(stroke)) showSessionFrames();
}

void EditController::cancelDrag() {
  if (!dragging_) return;
  dragging_ = false;
  emit dragEnded();
  showSessionFrames();
}

bool EditController::commit(const Stroke& stroke) {
  if (!canEdit()) return false;
  pending_ = stroke;
  EditSession* session = session_.get();
  setJob(Job::Commit);
  worker_->start(
      [session, stroke](const Progress& progress) { session->commit(stroke, progress); });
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
  if (job == Job::Commit) {
    if (cancelled || !error.isEmpty()) {
      showSessionFrames();  // drop the preview: the state is as it was
      if (cancelled) emit commitCancelled();
      if (!error.isEmpty()) emit errorOccurred(error);
      return;
    }
    const bool wasDirty = isDirty();
    redoStrokes_.clear();
    redoIds_.clear();
    doneIds_.push_back(nextId_++);
    afterHistoryMove(wasDirty);
    emit committed();
  } else if (job == Job::Save) {
    if (cancelled) return;
    if (!error.isEmpty()) {
      emit errorOccurred(error);
      return;
    }
    const bool wasDirty = isDirty();
    savedId_ = doneIds_.empty() ? 0 : doneIds_.back();
    lastSaved_ = saving_;
    if (wasDirty != isDirty()) emit dirtyChanged(isDirty());
    emit saved(QString::fromStdString(saving_.string()));
  }
}

void EditController::showSessionFrames() {
  if (!session_) return;
  if (!shown_) {
    shown_ = std::make_shared<Sequence>(session_->currentSequence());
  } else {
    for (int f = 0; f < session_->frameCount(); ++f) {
      Frame& frame = shown_->frames[static_cast<size_t>(f)];
      frame.vertices = session_->vertices(f);
      frame.centers = session_->centers(f);
    }
  }
  model_.replaceFrames(shown_);

  editedFrames_.assign(static_cast<size_t>(session_->frameCount()), 0.0f);
  float largest = 0.0f;
  for (int f = 0; f < session_->frameCount(); ++f) {
    const Points& offsets = session_->centerState(f).offsets;
    const float moved = offsets.rows() ? offsets.rowwise().norm().maxCoeff() : 0.0f;
    editedFrames_[static_cast<size_t>(f)] = moved;
    largest = std::max(largest, moved);
  }
  if (largest > 0.0f)
    for (float& value : editedFrames_)
      value /= largest;
  emit editedFramesChanged();
}

void EditController::afterHistoryMove(bool wasDirty) {
  showSessionFrames();
  emit historyChanged();
  if (wasDirty != isDirty()) emit dirtyChanged(isDirty());
}

bool EditController::canUndo() const {
  return session_ && !isBusy() && !dragging_ && session_->canUndo();
}

bool EditController::canRedo() const {
  return session_ && !isBusy() && !dragging_ && session_->canRedo() && !redoStrokes_.empty();
}

void EditController::undo() {
  goToState(doneCount() - 1);
}

void EditController::redo() {
  goToState(doneCount() + 1);
}

void EditController::goToState(int done) {
  const bool wasDirty = isDirty();
  bool moved = false;
  while (done < doneCount() && canUndo()) {
    redoStrokes_.push_back(session_->log().back());
    session_->undo();
    redoIds_.push_back(doneIds_.back());
    doneIds_.pop_back();
    moved = true;
  }
  while (done > doneCount() && canRedo()) {
    session_->redo();
    redoStrokes_.pop_back();
    doneIds_.push_back(redoIds_.back());
    redoIds_.pop_back();
    moved = true;
  }
  if (moved) {
    afterHistoryMove(wasDirty);
  } else {
    emit historyChanged();  // the dock asked for a state it cannot reach: show the real one
  }
}

QString EditController::describeStroke(const Stroke& stroke) const {
  const Falloff& falloff = stroke.brush.falloff;
  QString line = text(describe(stroke));
  line += QStringLiteral(" · %1").arg(text(toString(falloff.shape)));
  if (falloff.shape != FalloffShape::Constant) line += QStringLiteral(" r %1").arg(falloff.radius);
  line += QStringLiteral(", strength %1").arg(stroke.brush.strength);
  if (stroke.brush.affinityAware) line += QStringLiteral(", affinity");
  line += QStringLiteral(" · %1 carry, %2 neighbours")
              .arg(stroke.carry.method == CarryMethod::Rigid ? QStringLiteral("rigid")
                                                             : QStringLiteral("published"))
              .arg(stroke.carry.neighbors);
  if (stroke.carry.window.shape != WindowShape::All) {
    line += QStringLiteral(" · window %1 %2")
                .arg(text(toString(stroke.carry.window.shape)))
                .arg(stroke.carry.window.halfWidth);
  }
  return line;
}

QStringList EditController::historyTexts() const {
  QStringList lines;
  if (!session_) return lines;
  for (const Stroke& stroke : session_->log())
    lines << describeStroke(stroke);
  for (auto it = redoStrokes_.rbegin(); it != redoStrokes_.rend(); ++it)
    lines << describeStroke(*it);
  return lines;
}

bool EditController::isDirty() const {
  return (doneIds_.empty() ? 0 : doneIds_.back()) != savedId_;
}

std::filesystem::path EditController::defaultSaveTarget() const {
  std::filesystem::path input = QFile::encodeName(model_.folder()).toStdString();
  if (input.empty() && session_)
    input = std::filesystem::current_path() / session_->original().name;
  if (input.has_filename() == false) input = input.parent_path();
  std::filesystem::path target = defaultSaveFolder(input, std::chrono::system_clock::now());
  // Two saves within a second would get the same name; a save never goes over anything.
  const std::filesystem::path base = target;
  for (int n = 2; std::filesystem::exists(target); ++n)
    target = base.string() + "-" + std::to_string(n);
  return target;
}

bool EditController::startSave(const std::filesystem::path& target) {
  if (!session_ || isBusy() || dragging_) return false;
  saving_ = target;
  const std::filesystem::path input = QFile::encodeName(model_.folder()).toStdString();
  const EditSession* session = session_.get();
  setJob(Job::Save);
  worker_->start([session, target, input](const Progress& progress) {
    session->save(target, input, progress);
  });
  return true;
}

}  // namespace tvm
