#pragma once
// View > VR mode: switches the main window's scene onto an OpenXR headset (XrPresenter) and
// back; the status bar says the XR state, a missing runtime is said there and on stderr and
// the desktop goes on. Attached to a MainWindow from outside, so the window knows nothing
// of OpenXR. The controllers edit the window's own document (XrGrab through VrEditTarget):
// a grab previews in both views, its release commits on the window's worker with the
// progress shown in the headset and a pulse when it is done; a session that ends or is
// lost mid-grab cancels the stroke. View > VR scale sets how big the scene stands.
#include <QObject>
#include <QString>
#include <QTimer>
#include <memory>

class QAction;

namespace tvm {

class MainWindow;
class VrEditTarget;
class VrScaleMenu;
class XrGrab;
class XrPresenter;
struct XrInput;

class VrMode : public QObject {
  Q_OBJECT

 public:
  explicit VrMode(MainWindow& window);
  ~VrMode() override;
  QAction* action() const { return action_; }
  XrPresenter& presenter() { return *presenter_; }
  XrGrab& grab() { return *grab_; }
  VrScaleMenu& scale() { return *scale_; }
  // Turns VR mode on (false with the message in the status bar when it cannot) or off.
  bool setOn(bool on);
  // How long the headset's progress bar stays full after a job, so a short commit is seen.
  static constexpr int kProgressHoldMs = 400;

 private:
  void connectEditing();
  void onInput(const XrInput& input);
  void onBusy(bool busy);

  MainWindow& window_;
  XrPresenter* presenter_;
  std::unique_ptr<VrEditTarget> target_;
  std::unique_ptr<XrGrab> grab_;
  QAction* action_;
  VrScaleMenu* scale_;
  QTimer progressHold_;
  QString jobLabel_;  // the running job's name, kept for its "done"
};

}  // namespace tvm
