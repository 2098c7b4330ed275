#pragma once
// The Inspect mode's per-frame plot (Qt Charts): DFU, the chosen metric's mean and max
// magnitude and the cell-volume drift RMS against the frame on the left axis, the centers
// outside on the right one, and a vertical line at the current frame. A click anywhere on
// the plot asks for the frame under it (frameClicked), which the owner of the current frame
// answers with setCurrentFrame.
#include <QChartView>
#include <vector>

#include "pipeline/quality/frame_summary.h"

class QLineSeries;
class QValueAxis;

namespace tvm {

class FrameMetricsChart : public QChartView {
  Q_OBJECT

 public:
  explicit FrameMetricsChart(QWidget* parent = nullptr);

  // `distanceScale` divides distances (e.g. by the mean center spacing) for the axis.
  void setFrames(const std::vector<FrameSummary>& frames, CenterMetric metric,
                 double distanceScale = 1.0);
  void clear();
  void setCurrentFrame(int frame);
  int frameCount() const { return frames_; }
  // The widget position of frame `frame`'s point on the metric's max series (for tests and
  // tooltips).
  QPoint positionOf(int frame) const;
  // The series, named as in the legend: "DFU", "mean |…|", "max |…|", "cell-volume drift
  // RMS", "centers outside".
  QList<QLineSeries*> series() const;

 signals:
  void frameClicked(int frame);

 protected:
  void mousePressEvent(QMouseEvent* event) override;

 private:
  QLineSeries* addSeries(const QString& name, const QString& explanation, QValueAxis* axis);

  QValueAxis* frameAxis_;
  QValueAxis* valueAxis_;
  QValueAxis* countAxis_;
  QLineSeries* dfu_;
  QLineSeries* mean_;
  QLineSeries* max_;
  QLineSeries* drift_;
  QLineSeries* outside_;
  QLineSeries* current_;
  int frames_ = 0;
  int currentFrame_ = 0;
};

}  // namespace tvm
