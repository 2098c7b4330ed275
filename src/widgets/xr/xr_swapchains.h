#pragma once
// One colour swapchain per view (sRGB when the runtime offers it: the compositor then shows
// the image as the desktop does), and one depth swapchain per view when depth layers are
// submitted, with a GL framebuffer per view that the eye renderer draws into. GL calls need
// the session's context current (the viewport's).
#include <openxr/openxr.h>

#include <cstdint>
#include <vector>

namespace tvm {

class XrSwapchains {
 public:
  struct View {
    XrSwapchain colour = XR_NULL_HANDLE, depth = XR_NULL_HANDLE;
    int32_t width = 0, height = 0;
    std::vector<uint32_t> colourImages, depthImages;
    uint32_t framebuffer = 0;
  };

  // `depthFormat` (a GL internal format, 0 for none): also depth swapchains of it
  // (XR_KHR_composition_layer_depth) when the runtime offers it. Throws XrError.
  XrSwapchains(XrInstance instance, XrSession session,
               const std::vector<XrViewConfigurationView>& views, int64_t depthFormat);
  ~XrSwapchains();  // the session's GL context must be current
  XrSwapchains(const XrSwapchains&) = delete;
  XrSwapchains& operator=(const XrSwapchains&) = delete;

  int count() const { return static_cast<int>(views_.size()); }
  const View& view(int i) const { return views_[i]; }
  bool hasDepth() const { return depthFormat_ != 0; }
  int64_t colourFormat() const { return colourFormat_; }
  // Acquires and waits for view i's images and binds its framebuffer for drawing.
  void acquire(int i);
  void release(int i);  // unbinds and releases

 private:
  XrSwapchain create(const XrViewConfigurationView& v, int64_t format, bool depth);
  std::vector<uint32_t> images(XrSwapchain swapchain);

  XrInstance instance_;
  XrSession session_;
  int64_t colourFormat_ = 0, depthFormat_ = 0;
  std::vector<View> views_;
};

}  // namespace tvm
