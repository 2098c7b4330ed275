#include "widgets/xr/xr_presenter.h"

#include <QCoreApplication>
#include <QOpenGLContext>
#include <QOpenGLFunctions>

#include <algorithm>
#include <cstdio>

#include "widgets/vtk_viewport.h"
#include "widgets/xr/xr_connection.h"
#include "widgets/xr/xr_controllers.h"
#include "widgets/xr/xr_eye_overlay.h"
#include "widgets/xr/xr_eye_renderer.h"
#include "widgets/xr/xr_gl_binding.h"
#include "widgets/xr/xr_swapchains.h"

namespace tvm {

namespace {

void log(const QString& text) {
  std::fprintf(stderr, "tvm-studio: VR: %s\n", qPrintable(text));
}

}  // namespace

XrPresenter::XrPresenter(VtkViewport* viewport, QObject* parent)
    : QObject(parent),
      viewport_(viewport),
      overlay_(std::make_unique<XrEyeOverlay>(viewport->renderer())) {
  // A short interval, not 0: with a real runtime xrWaitFrame paces the loop; with one that
  // does not block, the desktop still gets its share of the event loop.
  timer_.setInterval(1);
  connect(&timer_, &QTimer::timeout, this, &XrPresenter::tick);
}

XrPresenter::~XrPresenter() {
  if (isActive()) teardown(false, QStringLiteral("the workstation closed"));
}

bool XrPresenter::isActive() const {
  return session_ != XR_NULL_HANDLE;
}

QString XrPresenter::stateName() const {
  if (!isActive()) return QStringLiteral("off");
  return QString::fromLatin1(sessionStateName(lifecycle_.state()).data());
}

bool XrPresenter::submitsDepth() const {
  return swapchains_ && swapchains_->hasDepth() && depthCopies_;
}

void XrPresenter::setSceneBounds(const Eigen::AlignedBox3d& bounds) {
  bounds_ = bounds;
  placed_ = false;
}

void XrPresenter::setSceneToRoom(const Similarity& placement) {
  sceneToRoom_ = placement;
  placed_ = true;
}

bool XrPresenter::start() {
  if (isActive()) return true;
  message_.clear();
  lifecycle_ = XrSessionLifecycle();
  framesRendered_ = 0;
  placed_ = false;
  depthCopies_ = true;
  try {
    connection_ = std::make_unique<XrConnection>();
    runtimeName_ = QString::fromStdString(connection_->runtimeName());
    log(QStringLiteral("runtime %1, system %2")
            .arg(runtimeName_, QString::fromStdString(connection_->systemName())));
    viewport_->makeCurrent();
    const QSurfaceFormat format = viewport_->context()->format();
    connection_->checkGraphicsRequirements(format.majorVersion(), format.minorVersion());
    session_ = createGlxSession(connection_->instance(), connection_->systemId());
    createSpaces();
    eyes_ = std::make_unique<XrEyeRenderer>(viewport_);
    const int64_t depth = connection_->hasDepthLayers() ? eyes_->depthFormat() : 0;
    swapchains_ = std::make_unique<XrSwapchains>(connection_->instance(), session_,
                                                 connection_->views(), depth);
    if (connection_->hasDepthLayers() && !swapchains_->hasDepth())
      log(QStringLiteral("no depth layer: the runtime has no swapchain format of VTK's depth "
                         "buffer (GL format 0x%1)")
              .arg(depth, 0, 16));
    controllers_ = std::make_unique<XrControllers>(*connection_, session_);
    viewport_->doneCurrent();
  } catch (const std::exception& e) {
    message_ = QString::fromUtf8(e.what());
    log(message_);
    teardown(false, message_);
    return false;
  }
  timer_.start();
  emit stateChanged(stateName());
  return true;
}

void XrPresenter::createSpaces() {
  const XrInstance instance = connection_->instance();
  uint32_t count = 0;
  check(instance, xrEnumerateReferenceSpaces(session_, 0, &count, nullptr),
        "xrEnumerateReferenceSpaces");
  std::vector<XrReferenceSpaceType> types(count);
  check(instance, xrEnumerateReferenceSpaces(session_, count, &count, types.data()),
        "xrEnumerateReferenceSpaces");
  stage_ = std::find(types.begin(), types.end(), XR_REFERENCE_SPACE_TYPE_STAGE) != types.end();
  XrReferenceSpaceCreateInfo info{};
  info.type = XR_TYPE_REFERENCE_SPACE_CREATE_INFO;
  info.poseInReferenceSpace.orientation.w = 1;
  info.referenceSpaceType = stage_ ? XR_REFERENCE_SPACE_TYPE_STAGE : XR_REFERENCE_SPACE_TYPE_LOCAL;
  check(instance, xrCreateReferenceSpace(session_, &info, &space_), "xrCreateReferenceSpace");
  if (!stage_) {
    // LOCAL's origin is at the head: the floor is about 1.6 m below it.
    log(QStringLiteral("no STAGE space, using LOCAL with the floor 1.6 m below its origin"));
  }
  info.referenceSpaceType = XR_REFERENCE_SPACE_TYPE_VIEW;
  check(instance, xrCreateReferenceSpace(session_, &info, &viewSpace_), "xrCreateReferenceSpace");
}

void XrPresenter::stop() {
  if (!isActive()) return;
  if (lifecycle_.requestExit()) {
    check(connection_->instance(), xrRequestExitSession(session_), "xrRequestExitSession");
  } else {
    teardown(false, QStringLiteral("VR mode switched off"));
  }
}

void XrPresenter::pulse(Hand hand, float amplitude, double seconds) {
  if (controllers_ && lifecycle_.hasInputFocus()) controllers_->pulse(hand, amplitude, seconds);
}

void XrPresenter::tick() {
  // What workers handed back since the last frame (a finished commit) first, so this frame
  // shows it: with the timer always due, the event loop could otherwise run another frame
  // (on llvmpipe, 100 ms) before delivering it.
  QCoreApplication::sendPostedEvents(nullptr, QEvent::MetaCall);
  if (!isActive()) return;
  try {
    pollEvents();
    if (isActive() && lifecycle_.isRunning()) frame();
  } catch (const XrError& e) {
    const bool lost = e.result() == XR_ERROR_SESSION_LOST || e.result() == XR_ERROR_INSTANCE_LOST;
    log(QString::fromUtf8(e.what()));
    if (isActive()) teardown(lost, QString::fromUtf8(e.what()));
  } catch (const std::exception& e) {
    log(QString::fromUtf8(e.what()));
    if (isActive()) teardown(false, QString::fromUtf8(e.what()));
  }
}

void XrPresenter::pollEvents() {
  const XrInstance instance = connection_->instance();
  XrEventDataBuffer event{};
  for (;;) {
    event.type = XR_TYPE_EVENT_DATA_BUFFER;
    event.next = nullptr;
    const XrResult result = check(instance, xrPollEvent(instance, &event), "xrPollEvent");
    if (result == XR_EVENT_UNAVAILABLE) return;
    if (event.type == XR_TYPE_EVENT_DATA_INSTANCE_LOSS_PENDING) {
      teardown(true, QStringLiteral("the OpenXR runtime is going away"));
      return;
    }
    if (event.type != XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED) continue;
    const auto& changed = reinterpret_cast<const XrEventDataSessionStateChanged&>(event);
    const XrSessionState before = lifecycle_.state();
    const XrCommand command = lifecycle_.onStateChanged(changed.state);
    log(QStringLiteral("session %1 → %2")
            .arg(QString::fromLatin1(sessionStateName(before).data()),
                 QString::fromLatin1(sessionStateName(changed.state).data())));
    if (!lifecycle_.warning().empty())
      log(QStringLiteral("unexpected transition %1")
              .arg(QString::fromStdString(lifecycle_.warning())));
    emit stateChanged(stateName());
    apply(command);
    if (!isActive()) return;
  }
}

void XrPresenter::apply(XrCommand command) {
  const XrInstance instance = connection_->instance();
  switch (command) {
    case XrCommand::BeginSession: {
      XrSessionBeginInfo begin{};
      begin.type = XR_TYPE_SESSION_BEGIN_INFO;
      begin.primaryViewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
      check(instance, xrBeginSession(session_, &begin), "xrBeginSession");
      began_ = true;
      break;
    }
    case XrCommand::EndSession:
      check(instance, xrEndSession(session_), "xrEndSession");
      began_ = false;
      break;
    case XrCommand::DestroySession:
      teardown(lifecycle_.wasLost(), lifecycle_.wasLost()
                                         ? QStringLiteral("the OpenXR runtime lost the session")
                                         : QStringLiteral("the VR session ended"));
      break;
    case XrCommand::None:
      break;
  }
}

}  // namespace tvm
