#include "widgets/timeline_widget.h"

#include "widgets/frame_marks_bar.h"

#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace tvm {

namespace {

// While frames change faster than this, the slider and label follow at this interval.
constexpr int kPlaybackRedrawMs = 100;

QToolButton* makeButton(QWidget* parent, QStyle::StandardPixmap icon, const QString& tip) {
  auto* button = new QToolButton(parent);
  button->setIcon(parent->style()->standardIcon(icon));
  button->setToolTip(tip);
  button->setAutoRaise(true);
  return button;
}

}  // namespace

TimelineWidget::TimelineWidget(QWidget* parent) : QWidget(parent) {
  first_ = makeButton(this, QStyle::SP_MediaSkipBackward, tr("First frame (Home)"));
  previous_ = makeButton(this, QStyle::SP_MediaSeekBackward, tr("Previous frame (Left)"));
  play_ = makeButton(this, QStyle::SP_MediaPlay, tr("Play / pause (Space)"));
  play_->setCheckable(true);
  next_ = makeButton(this, QStyle::SP_MediaSeekForward, tr("Next frame (Right)"));
  last_ = makeButton(this, QStyle::SP_MediaSkipForward, tr("Last frame (End)"));
  loop_ = makeButton(this, QStyle::SP_BrowserReload, tr("Loop playback"));
  loop_->setCheckable(true);
  loop_->setChecked(looping_);
  fpsBox_ = new QDoubleSpinBox(this);
  fpsBox_->setRange(0.5, 240.0);
  fpsBox_->setDecimals(1);
  fpsBox_->setSuffix(tr(" fps"));
  fpsBox_->setToolTip(tr("Playback rate (the sequence's own by default)"));
  fpsBox_->setKeyboardTracking(false);

  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setTickPosition(QSlider::TicksBelow);
  slider_->setPageStep(10);
  label_ = new QLabel(this);
  label_->setObjectName(QStringLiteral("frame"));
  label_->setMinimumWidth(label_->fontMetrics().horizontalAdvance(QStringLiteral("0000 / 0000")));
  label_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);

  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 2, 4, 2);
  for (QToolButton* button : {first_, previous_, play_, next_, last_})
    layout->addWidget(button);
  // The slider with the edited-frame marks right under it.
  marks_ = new FrameMarksBar(slider_, this);
  auto* track = new QVBoxLayout;
  track->setSpacing(0);
  track->addWidget(slider_);
  track->addWidget(marks_);
  layout->addLayout(track, 1);
  layout->addWidget(label_);
  layout->addWidget(loop_);
  layout->addWidget(fpsBox_);

  timer_ = new QTimer(this);
  // A precise timer so 25 or 30 fps does not drift to the coarse timer's 5 % slack.
  timer_->setTimerType(Qt::PreciseTimer);
  connect(timer_, &QTimer::timeout, this, &TimelineWidget::tick);
  redraw_ = new RateLimitedCall(
      kPlaybackRedrawMs, [this] { showFrame(); }, this);
  connect(slider_, &QSlider::valueChanged, this, &TimelineWidget::request);
  connect(first_, &QToolButton::clicked, this, [this] { request(0); });
  connect(previous_, &QToolButton::clicked, this, [this] { request(frame_ - 1); });
  connect(next_, &QToolButton::clicked, this, [this] { request(frame_ + 1); });
  connect(last_, &QToolButton::clicked, this, [this] { request(count_ - 1); });
  connect(play_, &QToolButton::toggled, this, [this](bool on) { on ? play() : pause(); });
  connect(loop_, &QToolButton::toggled, this, [this](bool on) { looping_ = on; });
  connect(fpsBox_, &QDoubleSpinBox::valueChanged, this, &TimelineWidget::setFps);

  setFps(fps_);
  setFrameCount(0);
}

void TimelineWidget::setFrameCount(int count) {
  count_ = std::max(count, 0);
  {
    const QSignalBlocker blocker(slider_);
    slider_->setRange(0, std::max(count_ - 1, 0));
    slider_->setTickInterval(std::max(1, count_ / 20));
  }
  if (count_ < 2) pause();
  setFrame(std::clamp(frame_, 0, std::max(count_ - 1, 0)));
  updateEnabled();
}

void TimelineWidget::setFrame(int frame, Redraw redraw) {
  frame_ = std::clamp(frame, 0, std::max(count_ - 1, 0));
  if (redraw == Redraw::RateLimited) {
    redraw_->request();
  } else {
    redraw_->cancel();
    showFrame();
  }
}

void TimelineWidget::showFrame() {
  const QSignalBlocker blocker(slider_);
  slider_->setValue(frame_);
  updateLabel();
  updateWindowBand();
}

void TimelineWidget::setFps(double fps) {
  fps_ = fps > 0.0 && std::isfinite(fps) ? fps : 30.0;
  timer_->setInterval(std::max(1, static_cast<int>(std::lround(1000.0 / fps_))));
  const QSignalBlocker blocker(fpsBox_);
  fpsBox_->setValue(fps_);
}

int TimelineWidget::tickIntervalMs() const {
  return timer_->interval();
}

void TimelineWidget::setLooping(bool looping) {
  looping_ = looping;
  const QSignalBlocker blocker(loop_);
  loop_->setChecked(looping);
}

void TimelineWidget::setTimeWindow(const TimeWindow& window) {
  window_ = window;
  updateWindowBand();
}

void TimelineWidget::updateWindowBand() {
  // "All" reaches every frame fully, the default: a band over everything would say nothing.
  if (window_.shape == WindowShape::All || count_ == 0) {
    marks_->setBand({});
    return;
  }
  std::vector<float> band(static_cast<size_t>(count_));
  for (int f = 0; f < count_; ++f)
    band[static_cast<size_t>(f)] = static_cast<float>(window_.weight(f, frame_));
  marks_->setBand(std::move(band));
}

bool TimelineWidget::isPlaying() const {
  return timer_->isActive();
}

void TimelineWidget::play() {
  if (count_ < 2 || isPlaying()) return;
  timer_->start();
  const QSignalBlocker blocker(play_);
  play_->setChecked(true);
  play_->setIcon(style()->standardIcon(QStyle::SP_MediaPause));
  emit playingChanged(true);
}

void TimelineWidget::pause() {
  const bool was = isPlaying();
  timer_->stop();
  {
    const QSignalBlocker blocker(play_);
    play_->setChecked(false);
    play_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
  }
  if (was) emit playingChanged(false);
}

void TimelineWidget::togglePlay() {
  isPlaying() ? pause() : play();
}

void TimelineWidget::tick() {
  if (frame_ + 1 < count_) {
    emit frameRequested(frame_ + 1);
  } else if (looping_) {
    emit frameRequested(0);
  } else {
    pause();
  }
}

void TimelineWidget::request(int frame) {
  if (count_ == 0) return;
  const int clamped = std::clamp(frame, 0, count_ - 1);
  // Until the model answers with setFrame() the slider shows the request; that is what the
  // user dragged to, so leave it.
  if (clamped != frame_) emit frameRequested(clamped);
}

void TimelineWidget::updateLabel() {
  // Frames count from 0 everywhere (the CLI, --frame, edit logs): the current one and the last.
  label_->setText(count_ == 0 ? QStringLiteral("– / –")
                              : QStringLiteral("%1 / %2").arg(frame_).arg(count_ - 1));
}

void TimelineWidget::updateEnabled() {
  const bool any = count_ > 0;
  for (QWidget* widget :
       std::initializer_list<QWidget*>{first_, previous_, next_, last_, slider_, fpsBox_})
    widget->setEnabled(any);
  play_->setEnabled(count_ > 1);
}

void TimelineWidget::setFrameMarks(std::vector<float> marks) {
  marks_->setMarks(std::move(marks));
}

const std::vector<float>& TimelineWidget::frameMarks() const {
  return marks_->marks();
}

void TimelineWidget::addTrackRow(QWidget* row) {
  // The column that holds the slider and its marks.
  for (int i = 0; i < layout()->count(); ++i) {
    auto* track = qobject_cast<QVBoxLayout*>(layout()->itemAt(i)->layout());
    if (track && track->indexOf(marks_) >= 0) {
      track->addWidget(row);
      return;
    }
  }
}

}  // namespace tvm
