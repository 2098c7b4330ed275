#pragma once
// A thin bar under the timeline's slider marking frames by a value in [0, 1] (how much each
// frame is edited): nothing at 0, a mark whose height grows with the value otherwise. It
// lines its marks up with the slider's handle positions.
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
  QSize sizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QSlider* slider_;
  std::vector<float> marks_;
};

}  // namespace tvm
