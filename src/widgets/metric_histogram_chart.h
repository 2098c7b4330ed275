#pragma once
// The Inspect mode's per-center histogram (Qt Charts): how many centers have their worst
// |value| of the chosen metric in each bin, drawn as filled steps, with the threshold as a
// red vertical line.
#include <QChartView>
#include <vector>

class QAreaSeries;
class QLineSeries;
class QValueAxis;

namespace tvm {

// Counts of `values` in `bins` equal bins over [0, top] (values above top go to the last).
std::vector<int> histogramCounts(const std::vector<float>& values, double top, int bins);

class MetricHistogramChart : public QChartView {
  Q_OBJECT

 public:
  explicit MetricHistogramChart(QWidget* parent = nullptr);

  // `magnitudes` (one per center), binned over [0, top]; `label` names the metric.
  void setValues(const std::vector<float>& magnitudes, double top, const QString& label);
  void setThreshold(double threshold);
  const std::vector<int>& counts() const { return counts_; }
  double threshold() const { return threshold_; }

 private:
  QValueAxis* valueAxis_;
  QValueAxis* countAxis_;
  QLineSeries* steps_;
  QAreaSeries* area_;
  QLineSeries* threshold_line_;
  std::vector<int> counts_;
  double threshold_ = 0;
};

}  // namespace tvm
