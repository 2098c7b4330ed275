#include "widgets/frame_metrics_chart.h"

#include <QChart>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QMouseEvent>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

#include "pipeline/quality/frame_figure_words.h"

namespace tvm {

namespace {

QString qstr(std::string_view text) {
  return QString::fromUtf8(text.data(), static_cast<qsizetype>(text.size()));
}

}  // namespace

FrameMetricsChart::FrameMetricsChart(QWidget* parent) : QChartView(parent) {
  setObjectName(QStringLiteral("frameMetricsChart"));
  auto* chart = new QChart;
  chart->setMargins(QMargins(4, 4, 4, 4));
  chart->legend()->setAlignment(Qt::AlignBottom);
  setChart(chart);
  setRenderHint(QPainter::Antialiasing);
  frameAxis_ = new QValueAxis(chart);
  frameAxis_->setTitleText(tr("frame"));
  frameAxis_->setLabelFormat(QStringLiteral("%d"));
  valueAxis_ = new QValueAxis(chart);
  countAxis_ = new QValueAxis(chart);
  countAxis_->setTitleText(tr("centers outside"));
  countAxis_->setLabelFormat(QStringLiteral("%d"));
  chart->addAxis(frameAxis_, Qt::AlignBottom);
  chart->addAxis(valueAxis_, Qt::AlignLeft);
  chart->addAxis(countAxis_, Qt::AlignRight);
  dfu_ = addSeries(tr("DFU"), qstr(words::kDfu), valueAxis_);
  mean_ = addSeries(tr("mean"), qstr(words::kMetricMean), valueAxis_);
  max_ = addSeries(tr("max"), qstr(words::kMetricMax), valueAxis_);
  drift_ = addSeries(tr("cell-volume drift RMS"), qstr(words::kCellVolumeDriftRms), valueAxis_);
  outside_ = addSeries(tr("centers outside"), qstr(words::kCentersOutside), countAxis_);
  current_ = addSeries(tr("current frame"), tr("the frame shown"), valueAxis_);
  current_->setPen(QPen(QColor(220, 30, 30), 1.5, Qt::DashLine));
  chart->legend()->markers(current_).front()->setVisible(false);
  setToolTip(tr("Per frame: %1.\n%2.\n%3.\n%4.\nClick a frame to show it.")
                 .arg(qstr(words::kDfu), qstr(words::kMetricMax), qstr(words::kCentersOutside),
                      qstr(words::kCellVolumeDriftRms)));
  setMinimumHeight(200);
}

QLineSeries* FrameMetricsChart::addSeries(const QString& name, const QString& explanation,
                                          QValueAxis* axis) {
  auto* series = new QLineSeries(chart());
  series->setName(name);
  series->setProperty("explanation", explanation);
  chart()->addSeries(series);
  series->attachAxis(frameAxis_);
  series->attachAxis(axis);
  return series;
}

QList<QLineSeries*> FrameMetricsChart::series() const {
  return {dfu_, mean_, max_, drift_, outside_};
}

void FrameMetricsChart::setFrames(const std::vector<FrameSummary>& frames, CenterMetric metric,
                                  double distanceScale) {
  frames_ = static_cast<int>(frames.size());
  const CenterMetricInfo& i = info(metric);
  const double k = i.unit == MetricUnit::Distance ? distanceScale : 1.0;
  QList<QPointF> dfu, mean, max, drift, outside;
  double top = 0;
  int most = 0;
  for (int f = 0; f < frames_; ++f) {
    const FrameSummary& s = frames[f];
    dfu << QPointF(f, s.dfu);
    mean << QPointF(f, s[metric].mean * k);
    max << QPointF(f, s[metric].max * k);
    drift << QPointF(f, s[CenterMetric::CellVolumeDrift].rms);
    outside << QPointF(f, s.outside);
    top = std::max({top, s.dfu, s[metric].max * k, s[CenterMetric::CellVolumeDrift].rms});
    most = std::max(most, s.outside);
  }
  dfu_->replace(dfu);
  mean_->replace(mean);
  max_->replace(max);
  drift_->replace(drift);
  outside_->replace(outside);
  const QString label = QString::fromUtf8(i.label.data(), static_cast<qsizetype>(i.label.size()));
  mean_->setName(tr("mean |%1|").arg(label));
  max_->setName(tr("max |%1|").arg(label));
  // The legend names the series; a long axis title would be cut off.
  valueAxis_->setTitleText(i.unit == MetricUnit::Distance && distanceScale != 1.0
                               ? tr("value (mean spacings)")
                               : tr("value"));
  frameAxis_->setRange(0, std::max(1, frames_ - 1));
  valueAxis_->setRange(0, top > 0 ? top * 1.05 : 1.0);
  countAxis_->setRange(0, std::max(1, most));
  countAxis_->setTickCount(std::clamp(most + 1, 2, 6));  // whole counts only
  setCurrentFrame(currentFrame_);
}

void FrameMetricsChart::clear() {
  setFrames({}, CenterMetric::Uniformity);
}

void FrameMetricsChart::setCurrentFrame(int frame) {
  currentFrame_ = frame;
  current_->replace({QPointF(frame, valueAxis_->min()), QPointF(frame, valueAxis_->max())});
}

QPoint FrameMetricsChart::positionOf(int frame) const {
  const QList<QPointF> points = max_->points();
  const QPointF value = frame >= 0 && frame < points.size() ? points[frame] : QPointF(frame, 0);
  return mapFromScene(chart()->mapToScene(chart()->mapToPosition(value, max_)));
}

void FrameMetricsChart::mousePressEvent(QMouseEvent* event) {
  // Anywhere above or below the plot's frame range: a point on the axis line is hit too.
  const QPointF at = chart()->mapFromScene(mapToScene(event->position().toPoint()));
  const QRectF plot = chart()->plotArea();
  if (event->button() == Qt::LeftButton && frames_ > 0 && at.x() >= plot.left() - 2 &&
      at.x() <= plot.right() + 2) {
    const QPointF value = chart()->mapToValue(at, max_);
    emit frameClicked(std::clamp(static_cast<int>(std::lround(value.x())), 0, frames_ - 1));
    event->accept();
    return;
  }
  QChartView::mousePressEvent(event);
}

}  // namespace tvm
