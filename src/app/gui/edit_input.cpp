#include "app/gui/edit_input.h"

#include "app/gui/edit_controller.h"
#include "app/gui/viewer_model.h"

namespace tvm {

namespace {

RotateAbout rotationAbout(int pivot, const Eigen::Vector3f& axis, float angle) {
  RotateAbout op;
  op.axis = axis;
  op.angle = angle;
  op.pivotCenter = pivot;
  return op;
}

}  // namespace

EditInput::EditInput(EditController& edit, ViewerModel& model, QObject* parent)
    : QObject(parent), edit_(edit), model_(model) {
  // The preview belongs to the dragged frame: stepping away ends the drag.
  connect(&model_, &ViewerModel::currentFrameChanged, this, [this](int frame) {
    if (isDragging() && frame != document_->dragStroke().frame) cancelDrag();
  });
}

void EditInput::setDocument(EditDocument* document) {
  document_ = document;
  if (document_) return;
  hovered_ = -1;  // a new sequence: nothing is under the pointer until it moves
  emit hoverChanged(-1);
}

void EditInput::setTool(EditTool tool) {
  if (tool == tool_) return;
  if (isDragging()) cancelDrag();
  tool_ = tool;
  emit toolChanged(tool);
}

void EditInput::setHoveredCenter(int center) {
  if (!document_ || center >= document_->session().centerCount()) center = -1;
  if (center == hovered_) return;
  hovered_ = center;
  emit hoverChanged(center);
}

bool EditInput::beginDrag(int center) {
  // The paint tool edits the document's mask (mask_painter.h), not the centers.
  if (tool_ == EditTool::Paint || !edit_.canEdit() || isPainting() || center < 0 ||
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

bool EditInput::beginGrab(int center) {
  if (!edit_.canEdit() || isPainting() || center < 0 ||
      center >= document_->session().centerCount())
    return false;
  RigidEffector still;
  still.center = center;
  return startDrag(center, still);
}

bool EditInput::startDrag(int center, Operation operation) {
  edit_.setSelectedCenter(center);
  try {
    return document_->beginDrag(edit_.strokeOf(std::move(operation)));
  } catch (const std::exception& error) {
    emit errorOccurred(QString::fromUtf8(error.what()));
    return false;
  }
}

void EditInput::dragRigid(const RigidEffector& motion) {
  if (isDragging() && std::holds_alternative<RigidEffector>(document_->dragStroke().operation))
    updateDrag(motion);
}

int EditInput::dragCenter() const {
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

Eigen::Vector3f EditInput::dragTranslation() const {
  if (!isDragging()) return Eigen::Vector3f::Zero();
  const auto* move = std::get_if<TranslateCenter>(&document_->dragStroke().operation);
  return move ? move->translation : Eigen::Vector3f::Zero();
}

void EditInput::updateDrag(Operation operation) {
  if (!isDragging() || edit_.isBusy()) return;
  try {
    document_->updateDrag(std::move(operation));
  } catch (const std::exception& error) {
    emit dragEnded();
    emit errorOccurred(QString::fromUtf8(error.what()));
    return;
  }
  emit previewChanged();
}

void EditInput::dragTo(const Eigen::Vector3f& translation) {
  if (!isDragging() || tool_ != EditTool::Move) return;
  updateDrag(TranslateCenter{dragCenter(), translation});
}

void EditInput::dragRotate(const Eigen::Vector3f& axis, float angle) {
  if (!isDragging() || tool_ != EditTool::Rotate) return;
  updateDrag(rotationAbout(dragCenter(), axis, angle));
}

void EditInput::dragScale(float factor) {
  if (!isDragging() || tool_ != EditTool::Scale) return;
  updateDrag(ScaleAbout{dragCenter(), factor});
}

void EditInput::endDrag() {
  if (isPainting()) {
    document_->endPaintDrag();
    emit paintingChanged();  // the row's final count, and undo is possible again
  }
  if (!isDragging()) return;
  const std::optional<Stroke> stroke = document_->endDrag();
  emit dragEnded();
  if (!stroke || !edit_.commit(*stroke)) emit previewDropped();
}

void EditInput::cancelDrag() {
  if (!isDragging()) return;
  document_->cancelDrag();
  emit dragEnded();
  emit previewDropped();
}

bool EditInput::paint(PaintMask mask, const QString& label) {
  // Like an edit: not while a job holds the document or the sequence plays.
  if (!edit_.canEdit() || isDragging()) return false;
  try {
    if (!isPainting()) {
      document_->beginPaintDrag(label.toStdString());
      emit paintingChanged();  // undo is off until the drag ends
    }
    if (mask == document_->mask()) return true;
    document_->paintDrag(std::move(mask));
  } catch (const std::exception& error) {
    emit errorOccurred(QString::fromUtf8(error.what()));
    return false;
  }
  emit maskPainted();
  return true;
}

}  // namespace tvm
