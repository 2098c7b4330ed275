#include "widgets/elided_label.h"

#include <QPainter>
#include <QStyle>

namespace tvm {

ElidedLabel::ElidedLabel(Qt::TextElideMode mode, QWidget* parent) : QLabel(parent), mode_(mode) {
  setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Preferred);
  setTextFormat(Qt::PlainText);
}

QSize ElidedLabel::minimumSizeHint() const {
  // Room for a few characters and the ellipsis.
  const QSize full = QLabel::minimumSizeHint();
  const int least = fontMetrics().horizontalAdvance(QStringLiteral("Mmm…")) +
                    contentsMargins().left() + contentsMargins().right();
  return {std::min(full.width(), least), full.height()};
}

QString ElidedLabel::shownText() const {
  return fontMetrics().elidedText(text(), mode_, contentsRect().width());
}

bool ElidedLabel::isElided() const {
  return shownText() != text();
}

void ElidedLabel::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  const QString shown = shownText();
  setToolTip(shown == text() ? QString() : text());
  style()->drawItemText(&painter, contentsRect(), static_cast<int>(alignment()), palette(),
                        isEnabled(), shown, foregroundRole());
}

}  // namespace tvm
