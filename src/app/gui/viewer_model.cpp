#include "app/gui/viewer_model.h"

#include <algorithm>

namespace tvm {

ViewerModel::ViewerModel(QObject* parent) : QObject(parent) {}

void ViewerModel::setSequence(std::shared_ptr<const Sequence> sequence, const QString& folder) {
  sequence_ = std::move(sequence);
  folder_ = folder;
  frame_ = 0;
  emit sequenceChanged();
  emit currentFrameChanged(frame_);
}

void ViewerModel::replaceFrames(std::shared_ptr<const Sequence> edited) {
  sequence_ = std::move(edited);
  frame_ = std::clamp(frame_, 0, std::max(frameCount() - 1, 0));
  emit framesReplaced();
}

void ViewerModel::setCurrentFrame(int frame) {
  const int clamped = std::clamp(frame, 0, std::max(frameCount() - 1, 0));
  if (clamped == frame_) return;
  frame_ = clamped;
  emit currentFrameChanged(frame_);
}

const Frame* ViewerModel::frame() const {
  if (!sequence_ || sequence_->frames.empty()) return nullptr;
  return &sequence_->frames[static_cast<size_t>(frame_)];
}

void ViewerModel::setMeshOpacity(double opacity) {
  const double clamped = std::clamp(opacity, 0.0, 1.0);
  if (clamped == meshOpacity_) return;
  meshOpacity_ = clamped;
  emit meshOpacityChanged(meshOpacity_);
}

void ViewerModel::setCentersVisible(bool visible) {
  if (visible == centersVisible_) return;
  centersVisible_ = visible;
  emit centersVisibleChanged(visible);
}

}  // namespace tvm
