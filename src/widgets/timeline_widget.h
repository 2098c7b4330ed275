#pragma once
// The timeline: a frame slider with first/step/play/last buttons, a loop switch, the playback
// rate (the sequence's frames per second unless the user changes it) and a "frame i / N"
// label. Under the slider, the edited frames' marks and the brush's time window: a band
// around the current frame (where the next edit is made) shaded by how strongly an edit
// there reaches each frame.
// It never changes the shown frame itself: user input and playback ticks become
// frameRequested(); whoever owns the current frame answers with setFrame(), which blocks
// the widget's signals (3D Slicer's sequence-browser rule).
#include <QWidget>
#include <vector>

#include "pipeline/edit/time_window.h"
#include "widgets/rate_limited_call.h"

class QDoubleSpinBox;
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
  // From the model: no frameRequested() back. RateLimited (playback) takes the frame at once
  // but redraws the slider, label and band at most ~10 times a second (rate_limited_call.h).
  enum class Redraw { Now, RateLimited };
  void setFrame(int frame, Redraw redraw = Redraw::Now);
  int frame() const { return frame_; }
  // The playback rate, in frames per second (the spin box shows it; no signal back).
  void setFps(double fps);
  double fps() const { return fps_; }
  int tickIntervalMs() const;
  void setLooping(bool looping);
  bool isLooping() const { return looping_; }

  // The brush's time window, drawn around the current frame.
  void setTimeWindow(const TimeWindow& window);
  const TimeWindow& timeWindow() const { return window_; }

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
  QToolButton* firstButton() const { return first_; }
  QToolButton* previousButton() const { return previous_; }
  QToolButton* nextButton() const { return next_; }
  QToolButton* lastButton() const { return last_; }
  QToolButton* loopButton() const { return loop_; }
  QDoubleSpinBox* fpsBox() const { return fpsBox_; }
  FrameMarksBar* marksBar() const { return marks_; }
  // Another bar under the slider and the edit marks, lined up with them (review marks).
  void addTrackRow(QWidget* row);

 signals:
  void frameRequested(int frame);
  void playingChanged(bool playing);

 private:
  void tick();
  void request(int frame);
  void updateLabel();
  void updateEnabled();
  void updateWindowBand();
  void showFrame();

  QSlider* slider_;
  FrameMarksBar* marks_;
  QToolButton* first_;
  QToolButton* previous_;
  QToolButton* play_;
  QToolButton* next_;
  QToolButton* last_;
  QToolButton* loop_;
  QDoubleSpinBox* fpsBox_;
  QLabel* label_;
  QTimer* timer_;
  RateLimitedCall* redraw_;
  int count_ = 0;
  int frame_ = 0;
  double fps_ = 30.0;
  bool looping_ = true;
  TimeWindow window_;
};

}  // namespace tvm
