#include "widgets/xr/xr_document_target.h"

#include <algorithm>

namespace tvm {

void XrDocumentTarget::setStroke(int frame, const Brush& brush, const CarrySettings& carry) {
  frame_ = frame;
  brush_ = brush;
  carry_ = carry;
}

Points XrDocumentTarget::centers() const {
  return document_.isDragging() ? document_.previewCenters() : document_.session().centers(frame_);
}

bool XrDocumentTarget::beginGrab(int center) {
  if (document_.isDragging() || document_.isPainting()) return false;
  RigidEffector still;
  still.center = center;
  if (!document_.beginDrag(document_.strokeOf(frame_, still, brush_, carry_))) return false;
  document_.select(center);
  return true;
}

void XrDocumentTarget::updateGrab(const RigidEffector& motion) {
  if (document_.isDragging()) document_.updateDrag(motion);
}

XrEditTarget::Commit XrDocumentTarget::endGrab() {
  if (!document_.isDragging()) return Commit::None;
  return document_.commitDrag() ? Commit::Done : Commit::None;
}

void XrDocumentTarget::cancelGrab() {
  if (document_.isDragging()) document_.cancelDrag();
}

void XrDocumentTarget::undo() {
  if (document_.canUndo()) document_.undo();
}

void XrDocumentTarget::redo() {
  if (document_.canRedo()) document_.redo();
}

void XrDocumentTarget::stepFrames(int step) {
  frame_ = std::clamp(frame_ + step, 0, document_.session().frameCount() - 1);
}

}  // namespace tvm
