#include "widgets/frame_marks_bar.h"

#include <QPainter>
#include <QSlider>
#include <QStyle>
#include <QStyleOptionSlider>
#include <algorithm>

namespace tvm {

namespace {

QStyleOptionSlider sliderOption(const QSlider* slider) {
  QStyleOptionSlider option;
  option.initFrom(slider);
  option.orientation = slider->orientation();
  option.minimum = slider->minimum();
  option.maximum = slider->maximum();
  return option;
}

int handleWidth(const QSlider* slider) {
  const QStyleOptionSlider option = sliderOption(slider);
  return slider->style()
      ->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderHandle, slider)
      .width();
}

}  // namespace

FrameMarksBar::FrameMarksBar(QSlider* slider, QWidget* parent) : QWidget(parent), slider_(slider) {
  setToolTip(tr("Edited frames, and the brush's time window around the current frame"));
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
}

void FrameMarksBar::setMarks(std::vector<float> marks) {
  marks_ = std::move(marks);
  update();
}

void FrameMarksBar::setBand(std::vector<float> band) {
  band_ = std::move(band);
  update();
}

QSize FrameMarksBar::sizeHint() const {
  return {100, 8};
}

int FrameMarksBar::span() const {
  return slider_->width() - handleWidth(slider_);
}

// Where the slider draws its handle for each value, as its style says.
int FrameMarksBar::frameX(int frame) const {
  const int offset =
      slider_->mapTo(parentWidget(), QPoint(0, 0)).x() - x() + handleWidth(slider_) / 2;
  return offset +
         QStyle::sliderPositionFromValue(slider_->minimum(), slider_->maximum(), frame, span());
}

int FrameMarksBar::columnWidth() const {
  const int frames = slider_->maximum() - slider_->minimum() + 1;
  return std::max(2, span() / std::max(frames, 1));
}

QColor FrameMarksBar::bandColor(float w) {
  QColor colour(70, 150, 255);
  colour.setAlphaF(0.85f * std::clamp(w, 0.0f, 1.0f));
  return colour;
}

void FrameMarksBar::paintEvent(QPaintEvent*) {
  if (marks_.empty() && band_.empty()) return;
  QPainter painter(this);
  const int width = columnWidth();
  // The band: frame columns side by side, so it reads as one shape with a soft edge.
  for (int f = 0; f < static_cast<int>(band_.size()); ++f) {
    const float w = band_[static_cast<size_t>(f)];
    if (!(w > 0.0f)) continue;
    const int left = (frameX(f - 1) + frameX(f)) / 2, right = (frameX(f) + frameX(f + 1)) / 2;
    painter.fillRect(left, 0, std::max(1, right - left), height(), bandColor(w));
  }
  const QColor colour(255, 170, 40);
  for (int f = 0; f < static_cast<int>(marks_.size()); ++f) {
    const float value = std::clamp(marks_[static_cast<size_t>(f)], 0.0f, 1.0f);
    if (value <= 0.0f) continue;
    const int h = std::max(2, static_cast<int>(value * height() + 0.5f));
    painter.fillRect(frameX(f) - width / 2, height() - h, width, h, colour);
  }
}

}  // namespace tvm
