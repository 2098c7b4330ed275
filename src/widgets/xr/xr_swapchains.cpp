#include "widgets/xr/xr_swapchains.h"

#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#define XR_USE_GRAPHICS_API_OPENGL
#include <openxr/openxr_platform.h>

#include <algorithm>

#include "widgets/xr/xr_error.h"

namespace tvm {

namespace {

constexpr int64_t kSrgb8Alpha8 = 0x8C43, kRgba8 = 0x8058;

QOpenGLExtraFunctions& gl() {
  QOpenGLContext* context = QOpenGLContext::currentContext();
  if (!context) throw Error("VR mode: no OpenGL context is current");
  return *context->extraFunctions();
}

int64_t pick(const std::vector<int64_t>& offered, std::initializer_list<int64_t> preferred) {
  for (int64_t f : preferred)
    if (std::find(offered.begin(), offered.end(), f) != offered.end()) return f;
  return 0;
}

}  // namespace

XrSwapchains::XrSwapchains(XrInstance instance, XrSession session,
                           const std::vector<XrViewConfigurationView>& views, int64_t depthFormat)
    : instance_(instance), session_(session) {
  uint32_t count = 0;
  check(instance, xrEnumerateSwapchainFormats(session, 0, &count, nullptr),
        "xrEnumerateSwapchainFormats");
  std::vector<int64_t> offered(count);
  check(instance, xrEnumerateSwapchainFormats(session, count, &count, offered.data()),
        "xrEnumerateSwapchainFormats");
  colourFormat_ = pick(offered, {kSrgb8Alpha8, kRgba8});
  if (!colourFormat_) throw Error("VR mode: the runtime offers neither SRGB8_ALPHA8 nor RGBA8");
  // Depth is blitted from VTK's buffer, which only works between identical formats.
  if (depthFormat) depthFormat_ = pick(offered, {depthFormat});

  QOpenGLExtraFunctions& f = gl();
  for (const XrViewConfigurationView& v : views) {
    View view;
    view.width = static_cast<int32_t>(v.recommendedImageRectWidth);
    view.height = static_cast<int32_t>(v.recommendedImageRectHeight);
    view.colour = create(v, colourFormat_, false);
    view.colourImages = images(view.colour);
    if (depthFormat_) {
      view.depth = create(v, depthFormat_, true);
      view.depthImages = images(view.depth);
    }
    f.glGenFramebuffers(1, &view.framebuffer);
    views_.push_back(std::move(view));
  }
}

XrSwapchains::~XrSwapchains() {
  QOpenGLContext* context = QOpenGLContext::currentContext();
  for (View& v : views_) {
    if (context && v.framebuffer)
      context->extraFunctions()->glDeleteFramebuffers(1, &v.framebuffer);
    if (v.colour != XR_NULL_HANDLE) xrDestroySwapchain(v.colour);
    if (v.depth != XR_NULL_HANDLE) xrDestroySwapchain(v.depth);
  }
}

XrSwapchain XrSwapchains::create(const XrViewConfigurationView& v, int64_t format, bool depth) {
  XrSwapchainCreateInfo info{};
  info.type = XR_TYPE_SWAPCHAIN_CREATE_INFO;
  info.usageFlags = depth ? XR_SWAPCHAIN_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT
                          : XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT;
  info.usageFlags |= XR_SWAPCHAIN_USAGE_TRANSFER_DST_BIT;  // VTK blits its frame in
  info.format = format;
  info.sampleCount = 1;
  info.width = v.recommendedImageRectWidth;
  info.height = v.recommendedImageRectHeight;
  info.faceCount = 1;
  info.arraySize = 1;
  info.mipCount = 1;
  XrSwapchain swapchain = XR_NULL_HANDLE;
  check(instance_, xrCreateSwapchain(session_, &info, &swapchain), "xrCreateSwapchain");
  return swapchain;
}

std::vector<uint32_t> XrSwapchains::images(XrSwapchain swapchain) {
  uint32_t count = 0;
  check(instance_, xrEnumerateSwapchainImages(swapchain, 0, &count, nullptr),
        "xrEnumerateSwapchainImages");
  std::vector<XrSwapchainImageOpenGLKHR> gl(count,
                                            {XR_TYPE_SWAPCHAIN_IMAGE_OPENGL_KHR, nullptr, 0});
  check(instance_,
        xrEnumerateSwapchainImages(swapchain, count, &count,
                                   reinterpret_cast<XrSwapchainImageBaseHeader*>(gl.data())),
        "xrEnumerateSwapchainImages");
  std::vector<uint32_t> names;
  for (const auto& image : gl)
    names.push_back(image.image);
  return names;
}

void XrSwapchains::acquire(int i) {
  View& v = views_[i];
  const auto take = [this](XrSwapchain s) {
    uint32_t index = 0;
    XrSwapchainImageAcquireInfo acquire{XR_TYPE_SWAPCHAIN_IMAGE_ACQUIRE_INFO, nullptr};
    check(instance_, xrAcquireSwapchainImage(s, &acquire, &index), "xrAcquireSwapchainImage");
    XrSwapchainImageWaitInfo wait{XR_TYPE_SWAPCHAIN_IMAGE_WAIT_INFO, nullptr, XR_INFINITE_DURATION};
    check(instance_, xrWaitSwapchainImage(s, &wait), "xrWaitSwapchainImage");
    return index;
  };
  QOpenGLExtraFunctions& f = gl();
  f.glBindFramebuffer(GL_FRAMEBUFFER, v.framebuffer);
  f.glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D,
                           v.colourImages[take(v.colour)], 0);
  if (v.depth != XR_NULL_HANDLE)
    f.glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D,
                             v.depthImages[take(v.depth)], 0);
}

void XrSwapchains::release(int i) {
  View& v = views_[i];
  QOpenGLExtraFunctions& f = gl();
  f.glBindFramebuffer(GL_FRAMEBUFFER, v.framebuffer);
  f.glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, 0, 0);
  if (v.depth != XR_NULL_HANDLE)
    f.glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, 0, 0);
  XrSwapchainImageReleaseInfo release{XR_TYPE_SWAPCHAIN_IMAGE_RELEASE_INFO, nullptr};
  check(instance_, xrReleaseSwapchainImage(v.colour, &release), "xrReleaseSwapchainImage");
  if (v.depth != XR_NULL_HANDLE)
    check(instance_, xrReleaseSwapchainImage(v.depth, &release), "xrReleaseSwapchainImage");
}

}  // namespace tvm
