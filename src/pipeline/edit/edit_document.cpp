#include "pipeline/edit/edit_document.h"

#include <algorithm>
#include <system_error>

#include "pipeline/edit/history_text.h"
#include "pipeline/formats/sequence_writer.h"
#include "pipeline/model/error.h"

namespace tvm {

namespace {

std::string openedText(const Stroke& stroke) {
  return historyText(stroke) + " (saved in the opened folder)";
}

}  // namespace

EditDocument::EditDocument(std::unique_ptr<EditSession> session, std::filesystem::path inputFolder)
    : session_(std::move(session)),
      inputFolder_(std::move(inputFolder)),
      history_(session_->settings().historyBytes) {
  readOpenedLog();
}

EditDocument::~EditDocument() = default;

void EditDocument::readOpenedLog() {
  if (inputFolder_.empty()) return;
  const std::filesystem::path file = inputFolder_ / "edits.json";
  std::error_code error;
  if (!std::filesystem::exists(file, error)) return;
  try {
    EditLog log = readEditLog(file);
    openedLogs_ = std::move(log.earlier);
    log.earlier.clear();
    openedLogs_.push_back(std::move(log));
  } catch (const Error& e) {
    // The frames opened fine: a damaged log only loses the story of how they came about.
    openedLogProblem_ = e.what();
  }
}

void EditDocument::replaceSession(std::unique_ptr<EditSession> session) {
  if (hasEdits() || drag_) throw Error("the session cannot change under edits");
  if (session->frameCount() != session_->frameCount() ||
      session->centerCount() != session_->centerCount())
    throw Error("the new session has other frames or centers");
  session_ = std::move(session);
}

void EditDocument::select(int center) {
  selected_ = center >= 0 && center < session_->centerCount() ? center : -1;
}

// ---- The paint mask

void EditDocument::restoreMask(PaintMask mask) {
  validateMask(mask, session_->centerCount());
  mask_ = std::move(mask);
}

bool EditDocument::changeMask(PaintMask mask, std::string label) {
  if (drag_ || paintDrag_) return false;
  validateMask(mask, session_->centerCount());
  const int changed = changedCenters(mask_, mask, session_->centerCount());
  if (changed == 0) return false;
  HistoryStep step;
  step.kind = HistoryStep::Kind::Mask;
  step.text = maskStepText(label, changed);
  step.before = mask_;
  step.after = mask;
  mask_ = std::move(mask);
  pushStep(std::move(step));
  return true;
}

void EditDocument::beginPaintDrag(std::string label) {
  if (drag_) return;
  if (paintDrag_) endPaintDrag();
  paintDrag_ = PaintDrag{std::move(label), mask_};
}

bool EditDocument::paintDrag(PaintMask mask) {
  if (!paintDrag_) return false;
  validateMask(mask, session_->centerCount());
  mask_ = std::move(mask);
  return true;
}

void EditDocument::endPaintDrag() {
  if (!paintDrag_) return;
  PaintDrag drag = std::move(*paintDrag_);
  paintDrag_.reset();
  const int changed = changedCenters(drag.before, mask_, session_->centerCount());
  if (changed == 0) return;  // it came back to where it began: no step
  HistoryStep step;
  step.kind = HistoryStep::Kind::Mask;
  step.text = maskStepText(drag.label, changed);
  step.before = std::move(drag.before);
  step.after = mask_;
  pushStep(std::move(step));
}

void EditDocument::cancelPaintDrag() {
  if (!paintDrag_) return;
  mask_ = std::move(paintDrag_->before);
  paintDrag_.reset();
}

// ---- A stroke in progress

Stroke EditDocument::strokeOf(int frame, Operation operation, const Brush& brush,
                              const CarrySettings& carry) const {
  Stroke stroke;
  stroke.frame = frame;
  stroke.operation = std::move(operation);
  stroke.brush = withMask(brush, mask_);
  stroke.carry = carry;
  stroke.mirror = mirror_;
  return stroke;
}

Stroke EditDocument::anchoredStroke(int frame, const Eigen::Vector3f& surfacePoint,
                                    Operation operation, const Brush& brush,
                                    const CarrySettings& carry) const {
  Stroke stroke = strokeOf(frame, std::move(operation), brush, carry);
  stroke.anchor = surfacePoint;
  stroke.brush.noFold = true;
  if (frame < 0 || frame >= session_->frameCount()) return stroke;  // commit says why
  const Points centers = session_->centers(frame);
  Eigen::Index nearest = 0;
  (centers.rowwise() - surfacePoint.transpose()).rowwise().squaredNorm().minCoeff(&nearest);
  std::visit(
      [&](auto& op) {
        using T = std::decay_t<decltype(op)>;
        if constexpr (std::is_same_v<T, TranslateCenter> || std::is_same_v<T, ScaleAbout> ||
                      std::is_same_v<T, RigidEffector>)
          op.center = static_cast<int32_t>(nearest);
      },
      stroke.operation);
  return stroke;
}

bool EditDocument::beginDrag(Stroke stroke) {
  if (drag_ || paintDrag_) return false;
  if (stroke.frame < 0 || stroke.frame >= session_->frameCount())
    throw Error("drag frame " + std::to_string(stroke.frame) + " out of range (0.." +
                std::to_string(session_->frameCount() - 1) + ")");
  Drag drag;
  drag.vertices = session_->vertices(stroke.frame);
  drag.centers = session_->centers(stroke.frame);
  // The frame's binding is built on first use: now, rather than on the first move.
  session_->binding(stroke.frame);
  drag.stroke = std::move(stroke);
  drag_ = std::move(drag);
  return true;
}

void EditDocument::updateDrag(Operation operation) {
  if (!drag_) return;
  drag_->stroke.operation = std::move(operation);
  try {
    drag_->vertices =
        session_->preview(drag_->stroke.frame, drag_->stroke, &drag_->centers, &drag_->report);
  } catch (...) {
    drag_.reset();
    throw;
  }
}

std::optional<Stroke> EditDocument::endDrag() {
  if (!drag_) return std::nullopt;
  Stroke stroke = std::move(drag_->stroke);
  drag_.reset();
  if (movesNothing(stroke.operation)) return std::nullopt;
  return stroke;
}

bool EditDocument::commitDrag(const Progress& progress) {
  const std::optional<Stroke> stroke = endDrag();
  if (!stroke) return false;
  commit(*stroke, progress);
  return true;
}

void EditDocument::cancelDrag() {
  drag_.reset();
}

// ---- Commits

void EditDocument::commit(const Stroke& stroke, const Progress& progress) {
  HistoryStep step;
  step.kind = HistoryStep::Kind::Edit;
  step.changes = session_->commit(stroke, progress);
  lastReport_ = step.changes.report;
  step.text = historyText(stroke);
  step.stroke = stroke;
  pushStep(std::move(step));
}

void EditDocument::replay(const EditLog& log, const Progress& progress, int* committed) {
  const size_t n = log.strokes.size();
  if (committed) *committed = 0;
  for (size_t i = 0; i < n; ++i) {
    Progress part;
    if (progress)
      part = [&](double f, std::string_view stage) {
        return progress((static_cast<double>(i) + f) / static_cast<double>(n), stage);
      };
    commit(log.strokes[i], part);
    if (committed) ++*committed;
  }
}

void EditDocument::pushStep(HistoryStep step) {
  step.id = nextId_++;
  for (HistoryStep& dropped : history_.push(std::move(step))) {
    if (!dropped.isEdit()) continue;
    settledLog_.push_back(std::move(dropped.stroke));
    settledEditId_ = dropped.id;
  }
}

// ---- The one history

bool EditDocument::canUndo() const {
  return !drag_ && !paintDrag_ && history_.canUndo();
}

bool EditDocument::canRedo() const {
  return !drag_ && !paintDrag_ && history_.canRedo();
}

void EditDocument::applyStep(const HistoryStep& step, bool after) {
  if (step.isEdit()) {
    session_->apply(step.changes, after);
  } else {
    mask_ = after ? step.after : step.before;  // the exact mask, bit for bit
  }
}

void EditDocument::undo() {
  if (canUndo()) applyStep(history_.undo(), false);
}

void EditDocument::redo() {
  if (canRedo()) applyStep(history_.redo(), true);
}

bool EditDocument::goTo(int applied) {
  bool moved = false;
  while (applied < appliedRows() && canUndo()) {
    undo();
    moved = true;
  }
  while (applied > appliedRows() && canRedo()) {
    redo();
    moved = true;
  }
  return moved;
}

std::vector<HistoryRow> EditDocument::rows() const {
  std::vector<HistoryRow> rows;
  for (const EditLog& log : openedLogs_)
    for (const Stroke& stroke : log.strokes)
      rows.push_back({openedText(stroke), HistoryRow::State::Opened});
  for (const Stroke& stroke : settledLog_)
    rows.push_back({historyText(stroke), HistoryRow::State::Settled});
  for (const HistoryStep& step : history_.done())
    rows.push_back({step.text, HistoryRow::State::Done});
  const auto& undone = history_.undone();
  for (auto it = undone.rbegin(); it != undone.rend(); ++it)
    rows.push_back({it->text, HistoryRow::State::Undone});
  return rows;
}

int EditDocument::fixedRows() const {
  size_t opened = 0;
  for (const EditLog& log : openedLogs_)
    opened += log.strokes.size();
  return static_cast<int>(opened + settledLog_.size());
}

int EditDocument::appliedRows() const {
  return fixedRows() + static_cast<int>(history_.done().size());
}

bool EditDocument::hasEdits() const {
  const auto isEdit = [](const HistoryStep& s) { return s.isEdit(); };
  return !settledLog_.empty() ||
         std::any_of(history_.done().begin(), history_.done().end(), isEdit) ||
         std::any_of(history_.undone().begin(), history_.undone().end(), isEdit);
}

std::vector<Stroke> EditDocument::log() const {
  std::vector<Stroke> strokes = settledLog_;
  for (const HistoryStep& step : history_.done())
    if (step.isEdit()) strokes.push_back(step.stroke);
  return strokes;
}

uint64_t EditDocument::lastEditId() const {
  const auto& done = history_.done();
  for (auto it = done.rbegin(); it != done.rend(); ++it)
    if (it->isEdit()) return it->id;
  return settledEditId_;
}

// ---- Saving

bool EditDocument::isDirty() const {
  return lastEditId() != savedId_;
}

std::filesystem::path EditDocument::defaultSaveTarget(
    std::chrono::system_clock::time_point now) const {
  std::filesystem::path input = inputFolder_;
  if (input.empty()) input = std::filesystem::current_path() / session_->original().name;
  if (!input.has_filename()) input = input.parent_path();
  const std::filesystem::path base = defaultSaveFolder(input, now);
  // Two saves within a second would get the same name; a save never goes over anything.
  std::filesystem::path target = base;
  for (int n = 2; std::filesystem::exists(target); ++n)
    target = base.string() + "-" + std::to_string(n);
  return target;
}

std::filesystem::path EditDocument::save(const std::filesystem::path& target,
                                         const Progress& progress) {
  EditLog log = editLog();
  log.earlier = openedLogs_;
  // The log is written into the temporary folder: the saved folder never lacks it.
  std::vector<std::string> warnings;
  const std::filesystem::path written = saveSequence(
      session_->currentSequence(), target, inputFolder_, progress,
      [&](const std::filesystem::path& folder) { writeEditLog(folder / "edits.json", log); },
      &warnings);
  lastSaveWarnings_ = std::move(warnings);
  savedId_ = lastEditId();
  lastSaved_ = written;
  return written;
}

}  // namespace tvm
