#pragma once
// The Inspect workspace's docks — controls, per-frame plot and histogram, outliers table,
// review notes — built hidden on the right and bottom of the main window, shown and hidden
// together (a workspace: the set of docks the Inspect toolbar button switches to).
#include <QList>

class QDockWidget;
class QMainWindow;
class QSortFilterProxyModel;
class QTableView;

namespace tvm {

class FrameMetricsChart;
class InspectControls;
class MetricHistogramChart;
class OutliersModel;
class ReviewPanel;

struct InspectDocks {
  InspectControls* controls = nullptr;
  FrameMetricsChart* frameChart = nullptr;
  MetricHistogramChart* histogram = nullptr;
  OutliersModel* outliers = nullptr;
  QSortFilterProxyModel* sortedOutliers = nullptr;
  QTableView* outliersView = nullptr;
  ReviewPanel* review = nullptr;
  QList<QDockWidget*> docks;

  void setVisible(bool visible) const;
};

InspectDocks buildInspectDocks(QMainWindow& window);

}  // namespace tvm
