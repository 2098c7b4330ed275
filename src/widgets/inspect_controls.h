#pragma once
// The Inspect dock's controls: which metric colours the centers (each with its explanation
// as the tooltip), the colour range and the threshold beyond which centers are drawn larger
// and counted as outliers, what else is drawn (the selected center's trail and voxel cell,
// the surface coloured by distance to the nearest center), and the measurement's progress
// with a Cancel button. It holds no metrics: the workspace fills it and listens.
#include <QWidget>
#include <vector>

#include "pipeline/quality/center_metric.h"
#include "widgets/metric_centers_presenter.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace tvm {

class InspectControls : public QWidget {
  Q_OBJECT

 public:
  explicit InspectControls(QWidget* parent = nullptr);

  // The metrics measured (the combo's items); keeps the chosen one when it is among them.
  void setMetrics(const std::vector<CenterMetric>& available);
  CenterMetric metric() const;
  void setMetric(CenterMetric metric);               // no signal back
  void setColoring(const MetricColoring& coloring);  // no signal back
  MetricColoring coloring() const;

  // Measuring: the progress bar and Cancel show; otherwise `status` says what is shown.
  void setBusy(bool busy);
  void setProgress(double fraction, const QString& stage);
  void setStatus(const QString& status);

  bool showsTrail() const;
  bool showsCell() const;
  bool colorsMeshByDistance() const;
  int trailHalfWindow() const;

 signals:
  void metricChosen(tvm::CenterMetric metric);
  void coloringEdited();
  void resetRangeRequested();
  void cancelRequested();
  void displayEdited();

 private:
  QComboBox* metric_;
  QDoubleSpinBox* min_;
  QDoubleSpinBox* max_;
  QDoubleSpinBox* threshold_;
  QPushButton* resetRange_;
  QCheckBox* trail_;
  QSpinBox* trailWindow_;
  QCheckBox* cell_;
  QCheckBox* meshDistance_;
  QProgressBar* progress_;
  QPushButton* cancel_;
  QLabel* status_;
};

}  // namespace tvm
