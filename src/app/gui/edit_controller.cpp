#include "app/gui/edit_controller.h"

#include <unistd.h>

#include <QFile>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <exception>
#include <numbers>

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

bool sameState(const CenterState& a, const CenterState& b) {
  if (a.offsets.rows() != b.offsets.rows() || a.rotations.size() != b.rotations.size())
    return false;
  return std::memcmp(a.offsets.data(), b.offsets.data(), sizeof(float) * a.offsets.size()) == 0 &&
         std::memcmp(a.rotations.data(), b.rotations.data(),
                     sizeof(Eigen::Quaternionf) * a.rotations.size()) == 0;
}

// True when the operation would move nothing (a click without a drag).
bool isIdentity(const Operation& operation) {
  return std::visit(
      [](const auto& op) {
        using T = std::decay_t<decltype(op)>;
        if constexpr (std::is_same_v<T, TranslateCenter> || std::is_same_v<T, TranslateCenters>) {
          return op.translation.isZero(0.0f);
        } else if constexpr (std::is_same_v<T, RotateAbout>) {
          return op.angle == 0.0f;
        } else if constexpr (std::is_same_v<T, ScaleAbout>) {
          return op.factor == 1.0f;
        } else {
          return op.centers.empty();
        }
      },
      operation);
}

RotateAbout rotationAbout(int pivot, const Eigen::Vector3f& axis, float angle) {
  RotateAbout op;
  op.axis = axis;
  op.angle = angle;
  op.pivotCenter = pivot;
  return op;
}

// How many centers have another effective weight or lock in `b` than in `a` (an empty
// weight list is all 1, so it equals one of all 1).
int changedCenters(const EditController::Mask& a, const EditController::Mask& b, int count) {
  auto weight = [](const std::vector<float>& paint, int i) {
    return paint.empty() ? 1.0f : paint[static_cast<size_t>(i)];
  };
  std::vector<char> lockA(static_cast<size_t>(count), 0), lockB(static_cast<size_t>(count), 0);
  for (const int32_t i : a.locked)
    if (i >= 0 && i < count) lockA[static_cast<size_t>(i)] = 1;
  for (const int32_t i : b.locked)
    if (i >= 0 && i < count) lockB[static_cast<size_t>(i)] = 1;
  const bool sizedA = a.paint.empty() || static_cast<int>(a.paint.size()) == count;
  const bool sizedB = b.paint.empty() || static_cast<int>(b.paint.size()) == count;
  if (!sizedA || !sizedB) return count;  // a mask of another sequence: all of it differs
  int changed = 0;
  for (int i = 0; i < count; ++i)
    if (weight(a.paint, i) != weight(b.paint, i) ||
        lockA[static_cast<size_t>(i)] != lockB[static_cast<size_t>(i)])
      ++changed;
  return changed;
}

EditController::Step editStep(uint64_t id) {
  EditController::Step step;
  step.id = id;
  return step;
}

float degrees(float radians) {
  return radians * 180.0f / std::numbers::pi_v<float>;
}

// The values the transform panel shows for an operation.
TransformValues valuesOf(const Operation& operation, EditTool fallback) {
  TransformValues v;
  v.tool = fallback;
  if (const auto* move = std::get_if<TranslateCenter>(&operation)) {
    v.tool = EditTool::Move;
    v.translation = move->translation;
  } else if (const auto* moves = std::get_if<TranslateCenters>(&operation)) {
    v.tool = EditTool::Move;
    v.translation = moves->translation;
  } else if (const auto* rotate = std::get_if<RotateAbout>(&operation)) {
    v.tool = EditTool::Rotate;
    v.angleDegrees = degrees(rotate->angle);
    const Eigen::Vector3f axis = rotate->axis.normalized();
    v.axis = TransformValues::Axis::View;
    for (int a = 0; a < 3; ++a)
      if (axis == Eigen::Vector3f::Unit(a)) v.axis = static_cast<TransformValues::Axis>(a);
  } else if (const auto* scale = std::get_if<ScaleAbout>(&operation)) {
    v.tool = EditTool::Scale;
    v.factor = scale->factor;
  }
  return v;
}

// What a bound vertex holds, layout included (bench_edit: ≤ 77 bytes of entries for k = 8,
// ~54 for automatic k, plus its block's share), rounded up.
constexpr double kBoundBytesPerVertex = 96;

size_t physicalMemoryBytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGESIZE);
  return pages > 0 && size > 0 ? static_cast<size_t>(pages) * static_cast<size_t>(size)
                               : size_t{4} << 30;
}

}  // namespace

EditController::EditController(ViewerModel& model, QObject* parent)
    : QObject(parent),
      model_(model),
      worker_(new BackgroundJob(this)),
      binder_(new BackgroundJob(this)),
      bindAheadBudget_(physicalMemoryBytes() / 4) {
  connect(&model_, &ViewerModel::sequenceChanged, this, [this] {
    keepBrush_ = false;  // a new sequence gets its own default radius
    // Painted weights and locks are per center of the previous sequence.
    brush_.brush.paint.clear();
    brush_.brush.locked.clear();
    onSequenceChanged();
  });
  // The preview belongs to the dragged frame: stepping away ends the drag.
  connect(&model_, &ViewerModel::currentFrameChanged, this, [this](int frame) {
    if (dragging_ && frame != dragFrame_) cancelDrag();
  });
  connect(worker_, &BackgroundJob::progress, this, &EditController::jobProgress);
  connect(worker_, &BackgroundJob::finished, this, &EditController::onJobFinished);
  connect(binder_, &BackgroundJob::finished, this, [this](bool cancelled, const QString& error) {
    if (!cancelled && error.isEmpty()) emit bindingFinished();
  });
  onSequenceChanged();
}

EditController::~EditController() {
  // The workers may be using the session: stop them before the session goes, without
  // delivering their outcome (the model may be gone already).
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
  session_.reset();
  preparing_.reset();
  shown_.reset();
  shownStates_.clear();
  editedFrames_.clear();
  dragging_ = false;
  hovered_ = selected_ = -1;
  // A session rebuilt for new surface settings has no edits (setBrushSettings): its
  // history is paint steps only, and the mask they restore is still the brush's.
  if (!keepBrush_) {
    done_.clear();
    undone_.clear();
  }
  redoStrokes_.clear();
  strokeOpen_ = false;
  strokeStep_ = 0;
  savedId_ = 0;
  lastSaved_.clear();
  if (wasBusy) emit busyChanged(false);
  const std::shared_ptr<const Sequence> sequence = model_.sequence();
  if (sequence && sequence->hasCenters() && !sequence->frames.empty()) {
    // The session copies the sequence, and the viewer gets its own copy to update in
    // place after edits: both are made on the worker, not on the GUI thread.
    auto prepared = std::make_shared<PreparedSession>();
    preparing_ = prepared;
    setJob(Job::Prepare);
    SessionSettings settings;
    settings.binding = brush_.surface;
    worker_->start([prepared, sequence, settings](const Progress& progress) {
      report(progress, 0.0, "preparing the editing session");
      prepared->session = std::make_unique<EditSession>(Sequence(*sequence), settings);
      // Visits every frame: computed here, not on the GUI thread (cached by the session).
      prepared->spacing = prepared->session->trajectoryAffinity().spacing();
      report(progress, 0.5, "preparing the editing session");
      prepared->shown = std::make_shared<Sequence>(*sequence);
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

void EditController::onPrepared() {
  const std::shared_ptr<PreparedSession> prepared = std::move(preparing_);
  if (!prepared || !prepared->session || !prepared->shown) return;
  const bool couldEdit = canEdit();
  session_ = std::move(prepared->session);
  shown_ = std::move(prepared->shown);
  shownStates_.assign(static_cast<size_t>(session_->frameCount()),
                      CenterState::identity(session_->centerCount()));
  // A session rebuilt for new surface settings keeps the user's brush.
  if (prepared->spacing > 0.0 && !keepBrush_)
    brush_.brush.falloff.radius = defaultBrushRadius(prepared->spacing);
  keepBrush_ = false;
  // The viewer shows the copy from now on, so the loaded sequence is not kept a third time.
  model_.replaceFrames(shown_);
  startBinding();
  emit sessionChanged();
  emit brushChanged();
  emit historyChanged();
  emit editedFramesChanged();
  if (couldEdit != canEdit()) emit editingEnabledChanged(canEdit());
}

void EditController::startBinding() {
  // Every frame's binding, so the first commit does not pay for it; edits go on meanwhile.
  const EditSession* session = session_.get();
  long long vertices = 0;
  for (const Frame& f : session->original().frames)
    vertices += f.vertices.rows();
  bindsAhead_ =
      static_cast<double>(vertices) * kBoundBytesPerVertex <= static_cast<double>(bindAheadBudget_);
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

namespace {

bool sameBinding(const BindingSettings& a, const BindingSettings& b) {
  return a.weights == b.weights && a.neighbors == b.neighbors;
}

}  // namespace

void EditController::setBrushSettings(const BrushSettings& settings) {
  const bool rebind = session_ && !sameBinding(settings.surface, session_->settings().binding);
  brush_ = settings;
  // The binding is the session's: while nothing is edited it is rebuilt at once (on the
  // worker, as after a load); with edits the new settings wait for the next session.
  if (rebind && canEdit() && !hasEdits()) {
    keepBrush_ = true;
    onSequenceChanged();
    return;
  }
  // Otherwise the session keeps its binding (the edits were made with it): the brush says so,
  // rather than showing settings that are not used.
  if (rebind) brush_.surface = session_->settings().binding;
  emit brushChanged();
}

void EditController::setTool(EditTool tool) {
  if (tool == tool_) return;
  if (dragging_) cancelDrag();
  tool_ = tool;
  emit toolChanged(tool);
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
  stroke.operation = dragOperation_;
  stroke.brush = brush_.brush;
  stroke.carry = brush_.carry;
  return stroke;
}

bool EditController::beginDrag(int center) {
  // The paint tool edits the brush's mask (mask_painter.h), not the centers.
  if (tool_ == EditTool::Paint || !canEdit() || center < 0 || center >= session_->centerCount())
    return false;
  setSelectedCenter(center);
  dragging_ = true;
  dragCenter_ = center;
  dragFrame_ = model_.currentFrame();
  dragTranslation_.setZero();
  switch (tool_) {
    case EditTool::Move:
      dragOperation_ = TranslateCenter{center, Eigen::Vector3f::Zero()};
      break;
    case EditTool::Rotate:
      dragOperation_ = rotationAbout(center, Eigen::Vector3f::UnitZ(), 0.0f);
      break;
    case EditTool::Scale:
      dragOperation_ = ScaleAbout{center, 1.0f};
      break;
    case EditTool::Paint:
      break;
  }
  previewVertices_ = session_->vertices(dragFrame_);
  previewCenters_ = session_->centers(dragFrame_);
  // The frame's binding is built on first use; build it now rather than on the first move.
  session_->binding(dragFrame_);
  return true;
}

void EditController::updateDrag(Operation operation) {
  if (!dragging_ || isBusy()) return;
  dragOperation_ = std::move(operation);
  try {
    previewVertices_ = session_->preview(dragFrame_, dragStroke(), &previewCenters_);
  } catch (const std::exception& error) {
    dragging_ = false;
    emit errorOccurred(QString::fromUtf8(error.what()));
    return;
  }
  emit previewChanged();
}

void EditController::dragTo(const Eigen::Vector3f& translation) {
  if (!dragging_ || tool_ != EditTool::Move) return;
  dragTranslation_ = translation;
  updateDrag(TranslateCenter{dragCenter_, translation});
}

void EditController::dragRotate(const Eigen::Vector3f& axis, float angle) {
  if (!dragging_ || tool_ != EditTool::Rotate) return;
  updateDrag(rotationAbout(dragCenter_, axis, angle));
}

void EditController::dragScale(float factor) {
  if (!dragging_ || tool_ != EditTool::Scale) return;
  updateDrag(ScaleAbout{dragCenter_, factor});
}

void EditController::endDrag() {
  endPaintStroke();
  if (!dragging_) return;
  const Stroke stroke = dragStroke();
  dragging_ = false;
  emit dragEnded();
  if (isIdentity(stroke.operation) || !commit(stroke)) showSessionFrames();
}

void EditController::cancelDrag() {
  if (!dragging_) return;
  dragging_ = false;
  emit dragEnded();
  showSessionFrames();
}

TransformValues EditController::currentValues() const {
  if (dragging_) return valuesOf(dragOperation_, tool_);
  if (session_ && !session_->log().empty()) {
    TransformValues v = valuesOf(session_->log().back().operation, tool_);
    if (v.tool == tool_) return v;
  }
  TransformValues v;
  v.tool = tool_;
  return v;
}

bool EditController::commitValues(const TransformValues& values, const Eigen::Vector3f& viewAxis) {
  if (!canEdit() || selected_ < 0) return false;
  Stroke stroke;
  stroke.frame = model_.currentFrame();
  stroke.brush = brush_.brush;
  stroke.carry = brush_.carry;
  switch (values.tool) {
    case EditTool::Move:
      stroke.operation = TranslateCenter{selected_, values.translation};
      break;
    case EditTool::Rotate: {
      const Eigen::Vector3f axis = values.axis == TransformValues::Axis::View
                                       ? viewAxis
                                       : Eigen::Vector3f::Unit(static_cast<int>(values.axis));
      stroke.operation =
          rotationAbout(selected_, axis, values.angleDegrees * std::numbers::pi_v<float> / 180.0f);
      break;
    }
    case EditTool::Scale:
      stroke.operation = ScaleAbout{selected_, values.factor};
      break;
    case EditTool::Paint:
      return false;
  }
  if (isIdentity(stroke.operation)) return false;
  return commit(stroke);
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

bool EditController::recover(const EditLog& log) {
  if (!canEdit() || log.strokes.empty()) return false;
  EditSession* session = session_.get();
  setJob(Job::Recover);
  recovering_ = static_cast<int>(log.strokes.size());
  worker_->start([session, log](const Progress& progress) { replay(*session, log, progress); });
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
    const bool wasDirty = isDirty();
    redoStrokes_.clear();
    undone_.clear();
    done_.push_back(editStep(nextId_++));
    afterHistoryMove(wasDirty);
    emit committed();
  } else if (job == Job::Recover) {
    // A replay commits stroke by stroke: whatever it got through before a cancel or an
    // error stays, one undo step each.
    const bool wasDirty = isDirty();
    const auto editsDone =
        std::count_if(done_.begin(), done_.end(), [](const Step& step) { return !step.paint; });
    const int replayed = static_cast<int>(session_->log().size() - editsDone);
    redoStrokes_.clear();
    undone_.clear();
    for (int i = 0; i < replayed; ++i)
      done_.push_back(editStep(nextId_++));
    afterHistoryMove(wasDirty);
    if (!error.isEmpty()) emit errorOccurred(error);
    emit recovered(replayed);
  } else if (job == Job::Save) {
    if (cancelled) return;
    if (!error.isEmpty()) {
      emit errorOccurred(error);
      return;
    }
    const bool wasDirty = isDirty();
    savedId_ = lastEditId();
    lastSaved_ = saving_;
    if (wasDirty != isDirty()) emit dirtyChanged(isDirty());
    emit saved(QString::fromStdString(saving_.string()));
  }
}

void EditController::showSessionFrames() {
  if (!session_ || !shown_) return;
  QElapsedTimer clock;
  clock.start();
  // Only frames whose centers changed since they were last shown get new vertices.
  lastFramesUpdated_ = 0;
  for (int f = 0; f < session_->frameCount(); ++f) {
    const CenterState& state = session_->centerState(f);
    CenterState& shownState = shownStates_[static_cast<size_t>(f)];
    if (sameState(state, shownState)) continue;
    Frame& frame = shown_->frames[static_cast<size_t>(f)];
    frame.vertices = session_->vertices(f);
    frame.centers = session_->centers(f);
    shownState = state;
    ++lastFramesUpdated_;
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
  lastShowSeconds_ = clock.nsecsElapsed() / 1e9;
}

void EditController::afterHistoryMove(bool wasDirty) {
  showSessionFrames();
  emit historyChanged();
  if (wasDirty != isDirty()) emit dirtyChanged(isDirty());
}

bool EditController::canUndo() const {
  if (!session_ || isBusy() || dragging_ || strokeOpen_ || done_.empty()) return false;
  return done_.back().paint || session_->canUndo();
}

bool EditController::canRedo() const {
  if (!session_ || isBusy() || dragging_ || strokeOpen_ || undone_.empty()) return false;
  return undone_.back().paint || (session_->canRedo() && !redoStrokes_.empty());
}

bool EditController::hasEdits() const {
  auto isEdit = [](const Step& step) { return !step.paint; };
  return std::any_of(done_.begin(), done_.end(), isEdit) ||
         std::any_of(undone_.begin(), undone_.end(), isEdit);
}

uint64_t EditController::lastEditId() const {
  for (auto it = done_.rbegin(); it != done_.rend(); ++it)
    if (!it->paint) return it->id;
  return 0;
}

void EditController::setMask(const Mask& mask) {
  brush_.brush.paint = mask.paint;
  brush_.brush.locked = mask.locked;
}

bool EditController::paintMask(Mask mask, const QString& label, bool drag) {
  // Like an edit: not while a job holds the session or the sequence plays.
  if (!canEdit() || dragging_) return false;
  if (drag) strokeOpen_ = true;
  const int count = session_->centerCount();
  const Mask current{brush_.brush.paint, brush_.brush.locked};
  if (changedCenters(current, mask, count) == 0) return true;  // nothing new to undo
  Step* open = drag && strokeStep_ != 0 && !done_.empty() && done_.back().id == strokeStep_
                   ? &done_.back()
                   : nullptr;
  setMask(mask);
  if (open) {
    open->changed = changedCenters(open->before, mask, count);
    open->after = std::move(mask);
  } else {
    // A new step, as a new edit would: what was undone cannot be redone any more.
    undone_.clear();
    redoStrokes_.clear();
    Step step;
    step.id = nextId_++;
    step.paint = true;
    step.before = current;
    step.after = std::move(mask);
    step.label = label;
    step.changed = changedCenters(step.before, step.after, count);
    done_.push_back(std::move(step));
    if (drag) strokeStep_ = done_.back().id;
  }
  emit brushChanged();
  emit maskChanged();
  // The row shows at once; a drag's count is brought up to date when it ends.
  if (!open) emit historyChanged();
  return true;
}

void EditController::restoreMask(Mask mask) {
  setMask(mask);
  emit brushChanged();
  emit maskChanged();
}

void EditController::endPaintStroke() {
  if (!strokeOpen_) return;
  strokeOpen_ = false;
  // A drag that came back to where it began (its centers painted as they were) is no step.
  if (strokeStep_ != 0 && !done_.empty() && done_.back().id == strokeStep_ &&
      done_.back().changed == 0)
    done_.pop_back();
  strokeStep_ = 0;
  emit historyChanged();  // the row's final count, and undo is possible again
}

void EditController::undo() {
  goToState(doneCount() - 1);
}

void EditController::redo() {
  goToState(doneCount() + 1);
}

void EditController::goToState(int done) {
  const bool wasDirty = isDirty();
  bool moved = false, masked = false;
  while (done < doneCount() && canUndo()) {
    Step step = std::move(done_.back());
    done_.pop_back();
    if (step.paint) {
      setMask(step.before);  // the exact mask before the step, bit for bit
      masked = true;
    } else {
      redoStrokes_.push_back(session_->log().back());
      session_->undo();
    }
    undone_.push_back(std::move(step));
    moved = true;
  }
  while (done > doneCount() && canRedo()) {
    Step step = std::move(undone_.back());
    undone_.pop_back();
    if (step.paint) {
      setMask(step.after);
      masked = true;
    } else {
      session_->redo();
      redoStrokes_.pop_back();
    }
    done_.push_back(std::move(step));
    moved = true;
  }
  if (masked) {
    emit brushChanged();
    emit maskChanged();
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
  // The Paint dock's mask (mask_painter.h): how many centers it holds back.
  const auto painted = std::count_if(stroke.brush.paint.begin(), stroke.brush.paint.end(),
                                     [](float w) { return w < 1.0f; });
  if (painted > 0) line += QStringLiteral(", %1 painted").arg(painted);
  if (!stroke.brush.locked.empty())
    line += QStringLiteral(", %1 locked").arg(stroke.brush.locked.size());
  line += QStringLiteral(" · %1 carry, %2 neighbours")
              .arg(text(toString(stroke.carry.method)))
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
  auto paintRow = [](const Step& step) {
    return step.changed == 1 ? tr("%1 (1 center)").arg(step.label)
                             : tr("%1 (%2 centers)").arg(step.label).arg(step.changed);
  };
  // The edits in order: the session's log for the applied ones, then the undone ones.
  // (The counts always match; the checks only keep a slip from reading out of bounds.)
  const std::vector<Stroke>& log = session_->log();
  size_t edit = 0;
  for (const Step& step : done_) {
    if (step.paint) {
      lines << paintRow(step);
    } else if (edit < log.size()) {
      lines << describeStroke(log[edit++]);
    }
  }
  auto redo = redoStrokes_.rbegin();
  for (auto it = undone_.rbegin(); it != undone_.rend(); ++it) {
    if (it->paint) {
      lines << paintRow(*it);
    } else if (redo != redoStrokes_.rend()) {
      lines << describeStroke(*redo++);
    }
  }
  return lines;
}

bool EditController::isDirty() const {
  // Paint steps are not: the mask is a brush setting, kept apart from the saved sequence.
  return lastEditId() != savedId_;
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

CommitTimings EditController::lastCommitTimings() const {
  return session_ ? session_->lastCommitTimings() : CommitTimings{};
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
