#pragma once
// A one-line label that gives up width gracefully: it asks for its full text's width but
// accepts far less, and then draws the text elided ("hum…wave") with the full text as its
// tooltip. The status bar's permanent labels are these, so a narrow window shortens them
// instead of cutting them off mid-glyph or pushing others out of sight.
#include <QLabel>

namespace tvm {

class ElidedLabel : public QLabel {
  Q_OBJECT

 public:
  explicit ElidedLabel(Qt::TextElideMode mode = Qt::ElideRight, QWidget* parent = nullptr);

  QSize minimumSizeHint() const override;
  // True when the last paint could not show the whole text.
  bool isElided() const;
  // The text as drawn at the current width.
  QString shownText() const;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  Qt::TextElideMode mode_;
};

}  // namespace tvm
