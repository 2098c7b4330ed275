#pragma once
// The timeline: a frame slider with step and play/pause buttons and a "frame i / N" label.
// It never changes the shown frame itself: user input and playback ticks become
// frameRequested(); whoever owns the current frame answers with setFrame(), which blocks
// the widget's signals (3D Slicer's sequence-browser rule).
#include <QWidget>
#include <vector>

class QLabel;
class QSlider;
class QTimer;
class QToolButton;

namespace tvm {

class FrameMarksBar;

class TimelineWidget : public QWidget {
  Q_OBJECT

 public:
  explicit TimelineWidget(QWidget* parent = nullptr);

  void setFrameCount(int count);  // 0 disables the timeline
  int frameCount() const { return count_; }
  void setFrame(int frame);  // from the model: no frameRequested() back
  int frame() const { return frame_; }
  void setFps(double fps);
  double fps() const { return fps_; }
  void setLooping(bool looping) { looping_ = looping; }

  // How much each frame is edited, in [0, 1], shown as marks under the slider.
  void setFrameMarks(std::vector<float> marks);
  const std::vector<float>& frameMarks() const;

  bool isPlaying() const;
  void play();
  void pause();
  void togglePlay();

  // Widgets for tests and shortcuts.
  QSlider* slider() const { return slider_; }
  QToolButton* playButton() const { return play_; }

 signals:
  void frameRequested(int frame);
  void playingChanged(bool playing);

 private:
  void tick();
  void request(int frame);
  void updateLabel();
  void updateEnabled();

  QSlider* slider_;
  FrameMarksBar* marks_;
  QToolButton* first_;
  QToolButton* previous_;
  QToolButton* play_;
  QToolButton* next_;
  QToolButton* last_;
  QLabel* label_;
  QTimer* timer_;
  int count_ = 0;
  int frame_ = 0;
  double fps_ = 30.0;
  bool looping_ = true;
};

}  // namespace tvm
