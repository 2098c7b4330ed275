#pragma once
// View > VR mode: switches the main window's scene onto an OpenXR headset (XrPresenter) and
// back; the status bar says the XR state, a missing runtime is said there and on stderr and
// the desktop goes on. Attached to a MainWindow from outside, so the window knows nothing
// of OpenXR.
#include <QObject>

class QAction;

namespace tvm {

class MainWindow;
class XrPresenter;

class VrMode : public QObject {
  Q_OBJECT

 public:
  explicit VrMode(MainWindow& window);
  ~VrMode() override;
  QAction* action() const { return action_; }
  XrPresenter& presenter() { return *presenter_; }
  // Turns VR mode on (false with the message in the status bar when it cannot) or off.
  bool setOn(bool on);

 private:
  MainWindow& window_;
  XrPresenter* presenter_;
  QAction* action_;
};

}  // namespace tvm
