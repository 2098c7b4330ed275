#pragma once
// VR mode's presenter: puts the viewport's scene on an OpenXR headset. It opens the runtime
// (xr_connection.h), makes a session with the viewport's own GL context (Xlib/GLX binding),
// a STAGE space (LOCAL when there is none), colour (and depth) swapchains per view and the
// controllers' actions; then a Qt timer drives the frame loop — events polled, xrWaitFrame /
// xrBeginFrame, the controllers read, each eye drawn from the same renderer with a camera
// from xrLocateViews, xrEndFrame — so the desktop window goes on as a mirror with its own
// camera. It knows VTK and OpenXR, not the main window nor the document: input goes to
// whoever set an input handler (xr_grab.h turns it into document calls), and the eyes also
// show the controllers and a progress bar (xr_eye_overlay.h).
#include <QObject>
#include <QString>
#include <QTimer>
#include <functional>
#include <memory>
#include <vector>

#include "widgets/xr/scene_placement.h"
#include "widgets/xr/xr_input.h"
#include "widgets/xr/xr_session_state.h"

namespace tvm {

class VtkViewport;
class XrConnection;
class XrControllers;
class XrEyeOverlay;
class XrEyeRenderer;
class XrSwapchains;

class XrPresenter : public QObject {
  Q_OBJECT

 public:
  explicit XrPresenter(VtkViewport* viewport, QObject* parent = nullptr);
  ~XrPresenter() override;

  // Opens the runtime and a session and starts the frame loop. False, with message() for a
  // person, when there is no runtime or it cannot run; the desktop is untouched then.
  bool start();
  // Asks the runtime to end the session; ended() comes when it has.
  void stop();
  bool isActive() const;
  const QString& message() const { return message_; }
  QString stateName() const;
  const QString& runtimeName() const { return runtimeName_; }

  // The scene's bounds (scene units) for its placement; placed in front of the head at the
  // first rendered frame and at recentre().
  void setSceneBounds(const Eigen::AlignedBox3d& bounds);
  void setPlacementSettings(const PlacementSettings& settings) { placementSettings_ = settings; }
  void recentre() { placed_ = false; }
  const Similarity& sceneToRoom() const { return sceneToRoom_; }
  void setSceneToRoom(const Similarity& placement);  // the world grab moves the scene
  // The head in the room at the last frame.
  const RigidPose& head() const { return head_; }
  // Near and far planes (metres) of the eye cameras and the depth layer.
  static constexpr double kNear = 0.05, kFar = 100;

  // Called each frame with the controllers, while the session has input focus.
  void setInputHandler(std::function<void(const XrInput&)> handler) {
    inputHandler_ = std::move(handler);
  }
  void pulse(Hand hand, float amplitude, double seconds);
  // The controllers' models and rays and the progress bar, drawn in the eyes only.
  XrEyeOverlay& overlay() { return *overlay_; }
  int framesRendered() const { return framesRendered_; }
  bool submitsDepth() const;  // depth swapchains made and VTK's depth copied into them

 signals:
  void stateChanged(const QString& state);
  // After each frame with both eyes drawn and submitted.
  void frameRendered(int frame);
  // The session is over and the desktop alone again; `lost` when the runtime lost it.
  void ended(bool lost, const QString& why);

 private:
  void tick();
  void pollEvents();
  void apply(XrCommand command);
  void frame();
  void renderViews(XrTime time, std::vector<XrCompositionLayerProjectionView>& views,
                   std::vector<XrCompositionLayerDepthInfoKHR>& depth);
  void locateHead(XrTime time);
  void createSpaces();
  void teardown(bool lost, const QString& why);

  VtkViewport* viewport_;
  QTimer timer_;
  std::unique_ptr<XrConnection> connection_;
  XrSession session_ = XR_NULL_HANDLE;
  XrSpace space_ = XR_NULL_HANDLE;      // STAGE, or LOCAL
  XrSpace viewSpace_ = XR_NULL_HANDLE;  // the head
  bool stage_ = false;
  bool began_ = false;
  std::unique_ptr<XrSwapchains> swapchains_;
  std::unique_ptr<XrControllers> controllers_;
  std::unique_ptr<XrEyeRenderer> eyes_;
  std::unique_ptr<XrEyeOverlay> overlay_;
  XrSessionLifecycle lifecycle_;
  std::function<void(const XrInput&)> inputHandler_;
  Eigen::AlignedBox3d bounds_{Eigen::Vector3d(-0.5, 0, -0.5), Eigen::Vector3d(0.5, 1.7, 0.5)};
  PlacementSettings placementSettings_;
  Similarity sceneToRoom_;
  bool placed_ = false;
  bool depthCopies_ = true;  // false once GL refused to copy VTK's depth
  RigidPose head_;
  int framesRendered_ = 0;
  QString message_, runtimeName_;
};

}  // namespace tvm
