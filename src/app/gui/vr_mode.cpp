#include "app/gui/vr_mode.h"

#include <vtkRenderer.h>
#include <QAction>
#include <QMenu>
#include <QMenuBar>
#include <QSignalBlocker>
#include <QStatusBar>

#include "app/gui/main_window.h"
#include "widgets/vtk_viewport.h"
#include "widgets/xr/xr_presenter.h"

namespace tvm {

VrMode::VrMode(MainWindow& window)
    : QObject(&window), window_(window), presenter_(new XrPresenter(window.viewport(), this)) {
  action_ = new QAction(tr("&VR mode"), this);
  action_->setCheckable(true);
  action_->setStatusTip(tr("Show the scene on an OpenXR headset (Monado, SteamVR)"));
  for (QAction* menu : window.menuBar()->actions())
    if (menu->menu() && menu->text() == tr("&View")) {
      menu->menu()->addSeparator();
      menu->menu()->addAction(action_);
    }
  connect(action_, &QAction::toggled, this, [this](bool on) { setOn(on); });
  connect(presenter_, &XrPresenter::stateChanged, this, [this](const QString& state) {
    window_.statusBar()->showMessage(tr("VR: %1").arg(state));
  });
  connect(presenter_, &XrPresenter::ended, this, [this](bool, const QString& why) {
    const QSignalBlocker block(action_);
    action_->setChecked(false);
    window_.statusBar()->showMessage(tr("VR mode off: %1").arg(why), 10000);
  });
}

VrMode::~VrMode() = default;

bool VrMode::setOn(bool on) {
  if (!on) {
    presenter_->stop();
    return true;
  }
  double bounds[6];
  window_.viewport()->renderer()->ComputeVisiblePropBounds(bounds);
  if (bounds[0] <= bounds[1])
    presenter_->setSceneBounds(
        Eigen::AlignedBox3d(Eigen::Vector3d(bounds[0], bounds[2], bounds[4]),
                            Eigen::Vector3d(bounds[1], bounds[3], bounds[5])));
  const bool started = presenter_->start();
  if (!started) {
    const QSignalBlocker block(action_);
    action_->setChecked(false);
    window_.statusBar()->showMessage(presenter_->message(), 30000);
  } else if (!action_->isChecked()) {
    const QSignalBlocker block(action_);
    action_->setChecked(true);
  }
  return started;
}

}  // namespace tvm
