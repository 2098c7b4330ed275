#include "app/gui/edit_docks.h"

#include <QDockWidget>
#include <QMainWindow>
#include <QMenu>
#include <QToolBar>

#include "app/gui/edit_controller.h"
#include "app/gui/edit_input.h"
#include "app/gui/edit_tool_actions.h"
#include "app/gui/mask_painter.h"
#include "app/gui/pen_pressure_brush.h"
#include "app/gui/transform_dock.h"
#include "widgets/brush_panel.h"
#include "widgets/history_panel.h"
#include "widgets/mask_panel.h"

namespace tvm {

namespace {

QDockWidget* addDock(QMainWindow& window, const QString& title, const QString& name,
                     QWidget* content) {
  auto* dock = new QDockWidget(title, &window);
  dock->setObjectName(name);
  dock->setWidget(content);
  window.addDockWidget(Qt::RightDockWidgetArea, dock);
  return dock;
}

}  // namespace

EditDocks::EditDocks(QMainWindow& window, EditController& edit, ViewerModel& model,
                     VtkViewport& viewport, const EditToolActions& tools)
    : QObject(&window), edit_(edit) {
  brushPanel_ = new BrushPanel(&window);
  brushPanel_->setObjectName(QStringLiteral("brushPanel"));
  brushDock_ = addDock(window, tr("Brush"), QStringLiteral("brush"), brushPanel_);
  historyPanel_ = new HistoryPanel(&window);
  historyPanel_->setObjectName(QStringLiteral("historyPanel"));
  historyDock_ = addDock(window, tr("History"), QStringLiteral("history"), historyPanel_);
  maskPanel_ = new MaskPanel(&window);
  maskPanel_->setObjectName(QStringLiteral("maskPanel"));
  paintDock_ = addDock(window, tr("Paint"), QStringLiteral("paint"), maskPanel_);
  // A tab beside the history, so the right docks keep their sizes; the paint tool raises it.
  window.tabifyDockWidget(historyDock_, paintDock_);
  historyDock_->raise();
  painter_ = new MaskPainter(edit_, model, *maskPanel_, &window);
  painter_->setObjectName(QStringLiteral("maskPainter"));
  connect(painter_, &MaskPainter::viewChanged, this, &EditDocks::overlayChanged);

  transform_ = new TransformDock(edit_, model, viewport, &window);
  window.addDockWidget(Qt::RightDockWidgetArea, transform_);

  QToolBar* bar = window.addToolBar(tr("Tools"));
  bar->setObjectName(QStringLiteral("tools"));
  tools.addTo(bar, nullptr);
  pen_ = new PenPressureBrush(viewport, edit_, *brushPanel_, this);
  connectEditing();
  brushPanel_->setSettings(edit_.brushSettings());
}

void EditDocks::connectEditing() {
  connect(brushPanel_, &BrushPanel::settingsEdited, &edit_, &EditController::setBrushSettings);
  connect(historyPanel_, &HistoryPanel::stateRequested, &edit_, &EditController::goToState);
  connect(&edit_.input(), &EditInput::toolChanged, paintDock_, [this](EditTool tool) {
    if (tool == EditTool::Paint) paintDock_->raise();
  });
  connect(&edit_, &EditController::brushChanged, this, [this] {
    // A pen stroke's pressure-scaled brush is not the user's setting: the dock keeps theirs.
    if (!pen_->isScaling()) brushPanel_->setSettings(edit_.brushSettings());  // blocks signals
  });
  connect(&edit_, &EditController::historyChanged, this, [this] {
    const HistoryRows rows = edit_.history();
    historyPanel_->setHistory(rows.texts, rows.applied, rows.fixed);
    brushPanel_->setSurfaceFixed(edit_.document() && edit_.document()->hasEdits());
  });
}

bool EditDocks::paintAt(int center) {
  return painter_->paintAt(center);
}

void EditDocks::addToViewMenu(QMenu* view) const {
  view->addSeparator();
  view->addAction(brushDock_->toggleViewAction());
  view->addAction(historyDock_->toggleViewAction());
  view->addAction(paintDock_->toggleViewAction());
  maskPanel_->addColoringActions(view->addMenu(tr("&Colour centers by")));
  view->addAction(transform_->toggleViewAction());
}

void EditDocks::updateEnabled() {
  historyPanel_->setEnabled(edit_.hasSession() && !edit_.isBusy());
}

}  // namespace tvm
