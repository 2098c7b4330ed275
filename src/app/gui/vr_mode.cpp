#include "app/gui/vr_mode.h"

#include <vtkRenderer.h>
#include <QAction>
#include <QMenu>
#include <QMenuBar>
#include <QSignalBlocker>
#include <QStatusBar>
#include <cmath>

#include "app/gui/edit_controller.h"
#include "app/gui/main_window.h"
#include "app/gui/vr_edit_target.h"
#include "app/gui/vr_scale_menu.h"
#include "widgets/vtk_viewport.h"
#include "widgets/xr/xr_eye_overlay.h"
#include "widgets/xr/xr_grab.h"
#include "widgets/xr/xr_presenter.h"

namespace tvm {

VrMode::VrMode(MainWindow& window)
    : QObject(&window),
      window_(window),
      presenter_(new XrPresenter(window.viewport(), this)),
      target_(std::make_unique<VrEditTarget>(window)) {
  XrGrab::Callbacks callbacks;
  callbacks.pulse = [this](Hand hand, float amplitude, double seconds) {
    presenter_->pulse(hand, amplitude, seconds);
  };
  callbacks.recentre = [this] { presenter_->recentre(); };
  grab_ = std::make_unique<XrGrab>(*target_, callbacks);
  presenter_->setInputHandler([this](const XrInput& input) { onInput(input); });

  action_ = new QAction(tr("&VR mode"), this);
  action_->setCheckable(true);
  action_->setStatusTip(tr("Show the scene on an OpenXR headset (Monado, SteamVR)"));
  scale_ = new VrScaleMenu(this);
  presenter_->setPlacementSettings(scale_->settings());
  connect(scale_, &VrScaleMenu::changed, this, [this](const PlacementSettings& settings) {
    presenter_->setPlacementSettings(settings);
    presenter_->recentre();
  });
  for (QAction* menu : window.menuBar()->actions())
    if (menu->menu() && menu->text() == tr("&View")) {
      menu->menu()->addSeparator();
      menu->menu()->addAction(action_);
      menu->menu()->addMenu(scale_->menu());
    }
  connect(action_, &QAction::toggled, this, [this](bool on) { setOn(on); });
  connect(presenter_, &XrPresenter::stateChanged, this, [this](const QString& state) {
    window_.statusBar()->showMessage(tr("VR: %1").arg(state));
  });
  connect(presenter_, &XrPresenter::ended, this, [this](bool, const QString& why) {
    grab_->cancel();  // a stroke held when the runtime went away changes nothing
    const QSignalBlocker block(action_);
    action_->setChecked(false);
    window_.statusBar()->showMessage(tr("VR mode off: %1").arg(why), 10000);
  });
  connectEditing();
}

VrMode::~VrMode() = default;

void VrMode::connectEditing() {
  EditController& edit = window_.editController();
  connect(&edit, &EditController::committed, this, [this] { grab_->commitFinished(true); });
  connect(&edit, &EditController::commitCancelled, this, [this] { grab_->commitFinished(false); });
  connect(&edit, &EditController::errorOccurred, this, [this] { grab_->commitFinished(false); });
  connect(&edit.jobs(), &EditJobs::busyChanged, this, &VrMode::onBusy);
  connect(&edit.jobs(), &EditJobs::progress, this, [this](double fraction) {
    if (!window_.editController().isBusy()) return;
    presenter_->overlay().setProgress(fraction);
    presenter_->overlay().setProgressLabel(
        tr("%1 %2 %").arg(jobLabel_).arg(std::lround(fraction * 100)).toStdString());
  });
  progressHold_.setSingleShot(true);
  progressHold_.setInterval(kProgressHoldMs);
  connect(&progressHold_, &QTimer::timeout, this,
          [this] { presenter_->overlay().setProgress(std::nullopt); });
}

// The headset shows a job's progress (the commit after a release, a save) as a bar with its
// name and percentage over it, full (and "done") for a moment once it is over.
void VrMode::onBusy(bool busy) {
  progressHold_.stop();
  if (!busy && !presenter_->isActive()) {  // a job done on the desktop: nothing to hold
    presenter_->overlay().setProgress(std::nullopt);
    return;
  }
  if (busy) jobLabel_ = window_.editController().jobs().label();
  presenter_->overlay().setProgress(busy ? 0.0 : 1.0);
  presenter_->overlay().setProgressLabel(
      (busy ? tr("%1…").arg(jobLabel_) : tr("%1: done").arg(jobLabel_)).toStdString());
  if (!busy) progressHold_.start();
}

void VrMode::onInput(const XrInput& input) {
  Similarity placement = presenter_->sceneToRoom();
  grab_->onInput(input, placement);
  if (grab_->isHoldingWorld()) presenter_->setSceneToRoom(placement);
  // Each ray reaches the center it points at beyond reach, else its full length.
  for (const Hand hand : {Hand::Left, Hand::Right}) {
    const XrPick& pointed = grab_->pointed(hand);
    presenter_->overlay().setRayLength(hand, pointed.center >= 0 && pointed.byRay
                                                 ? pointed.distance
                                                 : grab_->settings().pick.rayLength);
  }
}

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
