#include "app/gui/display_tool_bar.h"

#include <QCheckBox>
#include <QLabel>
#include <QMainWindow>
#include <QSignalBlocker>
#include <QSlider>
#include <QToolBar>

#include "app/gui/view_actions.h"
#include "app/gui/viewer_model.h"

namespace tvm {

namespace {

int sliderValue(double opacity) {
  return static_cast<int>(opacity * 100.0 + 0.5);
}

}  // namespace

DisplayToolBar::DisplayToolBar(QMainWindow& window, ViewerModel& model, ViewActions& view)
    : QObject(&window) {
  QToolBar* bar = window.addToolBar(tr("Display"));
  bar->setObjectName(QStringLiteral("display"));
  bar->setMovable(false);
  bar->addWidget(new QLabel(tr(" Mesh opacity "), bar));
  opacity_ = new QSlider(Qt::Horizontal, bar);
  opacity_->setObjectName(QStringLiteral("meshOpacity"));
  opacity_->setRange(0, 100);
  opacity_->setMaximumWidth(180);
  opacity_->setToolTip(tr("Mesh opacity: lower it to see the centers inside the body"));
  opacity_->setValue(sliderValue(model.meshOpacity()));
  bar->addWidget(opacity_);
  bar->addSeparator();
  centers_ = new QCheckBox(tr("Centers"), bar);
  centers_->setObjectName(QStringLiteral("showCenters"));
  centers_->setChecked(model.centersVisible());
  bar->addWidget(centers_);
  bar->addSeparator();
  view.addToToolBar(bar);

  connect(opacity_, &QSlider::valueChanged, this, [&model, &view](int value) {
    view.alphaEdited();  // moving the alpha asks for a see-through mesh
    model.setMeshOpacity(value / 100.0);
  });
  connect(centers_, &QCheckBox::toggled, &model, &ViewerModel::setCentersVisible);
  connect(&model, &ViewerModel::meshOpacityChanged, this, [this](double opacity) {
    const QSignalBlocker blocker(opacity_);
    opacity_->setValue(sliderValue(opacity));
  });
  connect(&model, &ViewerModel::centersVisibleChanged, this, [this](bool visible) {
    const QSignalBlocker blocker(centers_);
    centers_->setChecked(visible);
  });
}

}  // namespace tvm
