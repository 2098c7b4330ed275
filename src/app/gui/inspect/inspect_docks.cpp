#include "app/gui/inspect/inspect_docks.h"

#include <QDockWidget>
#include <QHeaderView>
#include <QMainWindow>
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QTableView>

#include "app/gui/inspect/outliers_model.h"
#include "widgets/frame_metrics_chart.h"
#include "widgets/inspect_controls.h"
#include "widgets/metric_histogram_chart.h"
#include "widgets/review_panel.h"

namespace tvm {

namespace {

QDockWidget* addDock(QMainWindow& window, const QString& title, const QString& name,
                     QWidget* content, Qt::DockWidgetArea area) {
  auto* dock = new QDockWidget(title, &window);
  dock->setObjectName(name);
  dock->setWidget(content);
  window.addDockWidget(area, dock);
  dock->hide();
  return dock;
}

}  // namespace

void InspectDocks::setVisible(bool visible) const {
  for (QDockWidget* dock : docks)
    dock->setVisible(visible);
}

InspectDocks buildInspectDocks(QMainWindow& window) {
  InspectDocks d;
  d.controls = new InspectControls(&window);
  d.frameChart = new FrameMetricsChart(&window);
  d.histogram = new MetricHistogramChart(&window);
  auto* plots = new QSplitter(Qt::Horizontal, &window);
  plots->addWidget(d.frameChart);
  plots->addWidget(d.histogram);
  plots->setStretchFactor(0, 3);
  plots->setStretchFactor(1, 1);

  d.outliers = new OutliersModel(&window);
  d.sortedOutliers = new QSortFilterProxyModel(&window);
  d.sortedOutliers->setSourceModel(d.outliers);
  d.outliersView = new QTableView(&window);
  d.outliersView->setObjectName(QStringLiteral("outliersTable"));
  d.outliersView->setModel(d.sortedOutliers);
  d.outliersView->setSortingEnabled(true);
  d.outliersView->sortByColumn(OutliersModel::Worst, Qt::DescendingOrder);
  d.outliersView->setSelectionBehavior(QAbstractItemView::SelectRows);
  d.outliersView->setSelectionMode(QAbstractItemView::SingleSelection);
  d.outliersView->verticalHeader()->hide();
  // Fixed widths: ResizeToContents measured every cell again on each metric switch.
  d.outliersView->horizontalHeader()->setDefaultSectionSize(96);
  d.outliersView->setToolTip(
      QObject::tr("The centers with the worst values of the chosen metric; select one to show "
                  "it at its worst frame, with its trail and its voxel cell"));

  d.review = new ReviewPanel(&window);
  d.docks << addDock(window, QObject::tr("Inspect"), QStringLiteral("inspect"), d.controls,
                     Qt::RightDockWidgetArea)
          << addDock(window, QObject::tr("Outliers"), QStringLiteral("outliers"), d.outliersView,
                     Qt::RightDockWidgetArea)
          << addDock(window, QObject::tr("Review"), QStringLiteral("review"), d.review,
                     Qt::RightDockWidgetArea)
          << addDock(window, QObject::tr("QA plots"), QStringLiteral("qaPlots"), plots,
                     Qt::BottomDockWidgetArea);
  window.tabifyDockWidget(d.docks[1], d.docks[2]);
  // The plots span the window under the timeline (beside it they were squeezed to its end).
  if (auto* timeline = window.findChild<QDockWidget*>(QStringLiteral("timeline")))
    window.splitDockWidget(timeline, d.docks[3], Qt::Vertical);
  d.docks[3]->setMinimumHeight(240);
  return d;
}

}  // namespace tvm
