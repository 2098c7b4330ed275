#pragma once
// A thin bar under the timeline's slider marking frames by a value in [0, 1] (how much each
// frame is edited): nothing at 0, a mark whose height grows with the value otherwise. Behind
// the marks, an optional band (the brush's time window): each frame's column shaded by its
// weight in [0, 1]. Marks and band line up with the slider's handle positions.
#include <QWidget>
#include <vector>

class QSlider;

namespace tvm {

class FrameMarksBar : public QWidget {
  Q_OBJECT

 public:
  FrameMarksBar(QSlider* slider, QWidget* parent = nullptr);

  // One value per frame (empty: no marks).
  void setMarks(std::vector<float> marks);
  const std::vector<float>& marks() const { return marks_; }
  // One weight per frame (empty: no band).
  void setBand(std::vector<float> band);
  const std::vector<float>& band() const { return band_; }
  // The x (in this bar) where `frame`'s column is centred, and the columns' width.
  int frameX(int frame) const;
  int columnWidth() const;
  // The band's colour at weight `w` over the bar's background.
  static QColor bandColor(float w);
  QSize sizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  int span() const;

  QSlider* slider_;
  std::vector<float> marks_;
  std::vector<float> band_;
};

}  // namespace tvm
