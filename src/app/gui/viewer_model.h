#pragma once
// What the viewer shows: the loaded sequence, the current frame and the display settings.
// Widgets write user input here and observe the change signals; they never talk to each
// other. Setters that do not change anything emit nothing, so observers can write back
// without loops.
#include <QObject>
#include <QString>
#include <memory>

#include "pipeline/model/sequence.h"

namespace tvm {

class ViewerModel : public QObject {
  Q_OBJECT

 public:
  explicit ViewerModel(QObject* parent = nullptr);

  // Replaces the sequence (null to close) and moves to its first frame.
  void setSequence(std::shared_ptr<const Sequence> sequence, const QString& folder = {});
  // Shows edited frames of the same sequence: keeps the folder and the current frame and
  // emits framesReplaced(), not sequenceChanged() (an edit is not a new sequence).
  void replaceFrames(std::shared_ptr<const Sequence> edited);
  const std::shared_ptr<const Sequence>& sequence() const { return sequence_; }
  const QString& folder() const { return folder_; }
  int frameCount() const { return sequence_ ? sequence_->frameCount() : 0; }

  void setCurrentFrame(int frame);  // clamped to the sequence
  int currentFrame() const { return frame_; }
  const Frame* frame() const;  // null without a sequence

  void setMeshOpacity(double opacity);
  double meshOpacity() const { return meshOpacity_; }
  void setCentersVisible(bool visible);
  bool centersVisible() const { return centersVisible_; }

 signals:
  void sequenceChanged();
  void framesReplaced();
  void currentFrameChanged(int frame);
  void meshOpacityChanged(double opacity);
  void centersVisibleChanged(bool visible);

 private:
  std::shared_ptr<const Sequence> sequence_;
  QString folder_;
  int frame_ = 0;
  // Translucent by default: the centers live inside the body.
  double meshOpacity_ = 0.55;
  bool centersVisible_ = true;
};

}  // namespace tvm
