// XrPresenter's frame loop and its teardown (the session setup is in xr_presenter.cpp).
#include <QOpenGLContext>
#include <QOpenGLFunctions>

#include <cstdio>

#include "widgets/vtk_viewport.h"
#include "widgets/xr/xr_connection.h"
#include "widgets/xr/xr_controllers.h"
#include "widgets/xr/xr_eye_overlay.h"
#include "widgets/xr/xr_eye_renderer.h"
#include "widgets/xr/xr_presenter.h"
#include "widgets/xr/xr_swapchains.h"

namespace tvm {

namespace {

RigidPose toPose(const XrPosef& p) {
  return {Eigen::Quaterniond(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z),
          {p.position.x, p.position.y, p.position.z}};
}

FovAngles toFov(const XrFovf& f) {
  return {f.angleLeft, f.angleRight, f.angleUp, f.angleDown};
}

// LOCAL space has its origin at the head, so its floor is a guess below it.
constexpr double kLocalFloor = -1.6;

}  // namespace

void XrPresenter::frame() {
  const XrInstance instance = connection_->instance();
  XrFrameWaitInfo wait{XR_TYPE_FRAME_WAIT_INFO, nullptr};
  XrFrameState state{XR_TYPE_FRAME_STATE, nullptr, 0, 0, XR_FALSE};
  check(instance, xrWaitFrame(session_, &wait, &state), "xrWaitFrame");
  XrFrameBeginInfo begin{XR_TYPE_FRAME_BEGIN_INFO, nullptr};
  check(instance, xrBeginFrame(session_, &begin), "xrBeginFrame");

  locateHead(state.predictedDisplayTime);
  XrInput input;
  input.frame = framesRendered_;
  input.seconds = static_cast<double>(state.predictedDisplayTime) * 1e-9;
  const bool focused =
      lifecycle_.hasInputFocus() && controllers_->sync(space_, state.predictedDisplayTime, input);
  if (focused && inputHandler_) {
    inputHandler_(input);
    if (!isActive()) return;  // the handler may have switched VR mode off
  }
  overlay_->update(focused ? &input : nullptr, head_, sceneToRoom_);

  std::vector<XrCompositionLayerProjectionView> views;
  std::vector<XrCompositionLayerDepthInfoKHR> depth;
  XrCompositionLayerProjection layer{};
  layer.type = XR_TYPE_COMPOSITION_LAYER_PROJECTION;
  const XrCompositionLayerBaseHeader* layers[] = {
      reinterpret_cast<const XrCompositionLayerBaseHeader*>(&layer)};
  viewport_->makeCurrent();
  const bool render = state.shouldRender && lifecycle_.isVisible();
  if (render) renderViews(state.predictedDisplayTime, views, depth);
  layer.space = space_;
  layer.viewCount = static_cast<uint32_t>(views.size());
  layer.views = views.data();

  XrFrameEndInfo end{};
  end.type = XR_TYPE_FRAME_END_INFO;
  end.displayTime = state.predictedDisplayTime;
  end.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
  end.layerCount = views.empty() ? 0 : 1;
  end.layers = layers;
  const XrResult ended = xrEndFrame(session_, &end);
  viewport_->doneCurrent();
  check(instance, ended, "xrEndFrame");
  if (!views.empty()) emit frameRendered(framesRendered_++);
}

void XrPresenter::locateHead(XrTime time) {
  XrSpaceLocation location{XR_TYPE_SPACE_LOCATION, nullptr, 0, {}};
  check(connection_->instance(), xrLocateSpace(viewSpace_, space_, time, &location),
        "xrLocateSpace");
  const XrSpaceLocationFlags valid =
      XR_SPACE_LOCATION_ORIENTATION_VALID_BIT | XR_SPACE_LOCATION_POSITION_VALID_BIT;
  if ((location.locationFlags & valid) != valid) return;
  head_ = toPose(location.pose);
  if (placed_) return;
  sceneToRoom_ = placeOnFloor(bounds_, placementSettings_, head_);
  if (!stage_) sceneToRoom_.translation.y() += kLocalFloor;
  placed_ = true;
}

void XrPresenter::renderViews(XrTime time, std::vector<XrCompositionLayerProjectionView>& views,
                              std::vector<XrCompositionLayerDepthInfoKHR>& depth) {
  XrViewLocateInfo locate{};
  locate.type = XR_TYPE_VIEW_LOCATE_INFO;
  locate.viewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
  locate.displayTime = time;
  locate.space = space_;
  XrViewState viewState{XR_TYPE_VIEW_STATE, nullptr, 0};
  uint32_t count = static_cast<uint32_t>(swapchains_->count());
  std::vector<XrView> located(count, {XR_TYPE_VIEW, nullptr, {}, {}});
  check(connection_->instance(),
        xrLocateViews(session_, &locate, &viewState, count, &count, located.data()),
        "xrLocateViews");
  const XrViewStateFlags valid =
      XR_VIEW_STATE_ORIENTATION_VALID_BIT | XR_VIEW_STATE_POSITION_VALID_BIT;
  if ((viewState.viewStateFlags & valid) != valid) return;  // nothing to show this frame

  QOpenGLFunctions* gl = QOpenGLContext::currentContext()->functions();
  GLint previous = 0;
  gl->glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
  views.resize(count);
  depth.resize(count);
  // The overlay shows in the eyes only, even when a call below throws.
  struct Drawing {
    XrEyeOverlay& overlay;
    explicit Drawing(XrEyeOverlay& o) : overlay(o) { overlay.setDrawing(true); }
    ~Drawing() { overlay.setDrawing(false); }
  } drawing(*overlay_);
  for (uint32_t i = 0; i < count; ++i) {
    const XrSwapchains::View& target = swapchains_->view(static_cast<int>(i));
    swapchains_->acquire(static_cast<int>(i));
    const EyeCamera eye =
        eyeCameraInScene(toPose(located[i].pose), toFov(located[i].fov), sceneToRoom_, kNear, kFar);
    const bool withDepth = target.depth != XR_NULL_HANDLE && depthCopies_;
    if (!eyes_->render(eye, target.width, target.height, withDepth) && withDepth) {
      depthCopies_ = false;  // GL refused the blit: stop submitting depth
      std::fprintf(stderr, "tvm-studio: VR: VTK's depth cannot be copied; no depth layer\n");
    }
    swapchains_->release(static_cast<int>(i));

    XrCompositionLayerProjectionView& v = views[i];
    v = {XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW,
         nullptr,
         located[i].pose,
         located[i].fov,
         {target.colour, {{0, 0}, {target.width, target.height}}, 0}};
    if (withDepth && depthCopies_) {
      depth[i] = {XR_TYPE_COMPOSITION_LAYER_DEPTH_INFO_KHR,
                  nullptr,
                  {target.depth, {{0, 0}, {target.width, target.height}}, 0},
                  0.0f,
                  1.0f,
                  static_cast<float>(kNear),
                  static_cast<float>(kFar)};
      v.next = &depth[i];
    }
  }
  gl->glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
}

void XrPresenter::teardown(bool lost, const QString& why) {
  timer_.stop();
  const bool hadSession = session_ != XR_NULL_HANDLE;
  viewport_->makeCurrent();  // the swapchains' textures and framebuffers live in its context
  eyes_.reset();
  controllers_.reset();
  swapchains_.reset();
  if (viewSpace_ != XR_NULL_HANDLE) xrDestroySpace(viewSpace_);
  if (space_ != XR_NULL_HANDLE) xrDestroySpace(space_);
  viewSpace_ = space_ = XR_NULL_HANDLE;
  if (began_ && !lost) xrEndSession(session_);  // stopping from an error: best effort
  began_ = false;
  if (hadSession) xrDestroySession(session_);
  session_ = XR_NULL_HANDLE;
  viewport_->doneCurrent();
  connection_.reset();
  if (!hadSession) return;
  std::fprintf(stderr, "tvm-studio: VR: back to the desktop: %s\n", qPrintable(why));
  emit stateChanged(stateName());
  emit ended(lost, why);
  viewport_->render();
}

}  // namespace tvm
