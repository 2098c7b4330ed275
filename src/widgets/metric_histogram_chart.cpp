#include "widgets/metric_histogram_chart.h"

#include <QAreaSeries>
#include <QChart>
#include <QLegend>
#include <QLineSeries>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

#include "pipeline/quality/frame_figure_words.h"

namespace tvm {

namespace {

constexpr int kBins = 30;

}  // namespace

std::vector<int> histogramCounts(const std::vector<float>& values, double top, int bins) {
  std::vector<int> counts(static_cast<size_t>(std::max(1, bins)), 0);
  const double width = top > 0 ? top / static_cast<double>(counts.size()) : 1.0;
  for (float v : values) {
    if (!std::isfinite(v)) continue;
    const auto bin = static_cast<long>(std::floor(std::max(0.0, static_cast<double>(v)) / width));
    ++counts[static_cast<size_t>(std::clamp<long>(bin, 0, static_cast<long>(counts.size()) - 1))];
  }
  return counts;
}

MetricHistogramChart::MetricHistogramChart(QWidget* parent) : QChartView(parent) {
  setObjectName(QStringLiteral("metricHistogram"));
  auto* chart = new QChart;
  chart->setMargins(QMargins(4, 4, 4, 4));
  chart->legend()->hide();
  setChart(chart);
  setRenderHint(QPainter::Antialiasing);
  valueAxis_ = new QValueAxis(chart);
  countAxis_ = new QValueAxis(chart);
  countAxis_->setTitleText(tr("centers"));
  countAxis_->setLabelFormat(QStringLiteral("%d"));
  chart->addAxis(valueAxis_, Qt::AlignBottom);
  chart->addAxis(countAxis_, Qt::AlignLeft);
  steps_ = new QLineSeries(chart);
  area_ = new QAreaSeries(steps_);
  area_->setBrush(QColor(70, 110, 180, 160));
  area_->setPen(QPen(QColor(40, 70, 140), 1));
  chart->addSeries(area_);
  threshold_line_ = new QLineSeries(chart);
  threshold_line_->setPen(QPen(QColor(220, 30, 30), 2));
  chart->addSeries(threshold_line_);
  for (QAbstractSeries* s :
       {static_cast<QAbstractSeries*>(area_), static_cast<QAbstractSeries*>(threshold_line_)}) {
    s->attachAxis(valueAxis_);
    s->attachAxis(countAxis_);
  }
  setToolTip(QString::fromUtf8(words::kCenterHistogram.data(),
                               static_cast<qsizetype>(words::kCenterHistogram.size())));
  setMinimumHeight(160);
}

void MetricHistogramChart::setValues(const std::vector<float>& magnitudes, double top,
                                     const QString& label) {
  const double range = top > 0 ? top : 1.0;
  counts_ = histogramCounts(magnitudes, range, kBins);
  const double width = range / kBins;
  QList<QPointF> points;
  int most = 0;
  for (int b = 0; b < kBins; ++b) {
    points << QPointF(b * width, counts_[b]) << QPointF((b + 1) * width, counts_[b]);
    most = std::max(most, counts_[b]);
  }
  steps_->replace(points);
  valueAxis_->setTitleText(tr("worst |%1| per center").arg(label));
  valueAxis_->setRange(0, range);
  countAxis_->setRange(0, std::max(1, most));
  setThreshold(threshold_);
}

void MetricHistogramChart::setThreshold(double threshold) {
  threshold_ = threshold;
  threshold_line_->replace(
      {QPointF(threshold, countAxis_->min()), QPointF(threshold, countAxis_->max())});
}

}  // namespace tvm
