#include "widgets/frame_marks_bar.h"

#include <QPainter>
#include <QSlider>
#include <QStyle>
#include <QStyleOptionSlider>
#include <algorithm>

namespace tvm {

FrameMarksBar::FrameMarksBar(QSlider* slider, QWidget* parent) : QWidget(parent), slider_(slider) {
  setToolTip(tr("Edited frames"));
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
}

void FrameMarksBar::setMarks(std::vector<float> marks) {
  marks_ = std::move(marks);
  update();
}

QSize FrameMarksBar::sizeHint() const {
  return {100, 6};
}

void FrameMarksBar::paintEvent(QPaintEvent*) {
  if (marks_.empty()) return;
  QPainter painter(this);
  // Where the slider draws its handle for each value, as its style says.
  QStyleOptionSlider option;
  option.initFrom(slider_);
  option.orientation = slider_->orientation();
  option.minimum = slider_->minimum();
  option.maximum = slider_->maximum();
  const QRect handle = slider_->style()->subControlRect(QStyle::CC_Slider, &option,
                                                        QStyle::SC_SliderHandle, slider_);
  const int span = slider_->width() - handle.width();
  const int offset = slider_->mapTo(parentWidget(), QPoint(0, 0)).x() - x() + handle.width() / 2;
  const QColor colour(255, 170, 40);
  const int count = static_cast<int>(marks_.size());
  const int width = std::max(2, span / std::max(count, 1));
  for (int f = 0; f < count; ++f) {
    const float value = std::clamp(marks_[static_cast<size_t>(f)], 0.0f, 1.0f);
    if (value <= 0.0f) continue;
    const int at =
        offset + QStyle::sliderPositionFromValue(option.minimum, option.maximum, f, span);
    const int h = std::max(2, static_cast<int>(value * height() + 0.5f));
    painter.fillRect(at - width / 2, height() - h, width, h, colour);
  }
}

}  // namespace tvm
