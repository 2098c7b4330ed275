// GL texture swapchains in the application's context, and their read-back to image files.
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "test_runtime.h"

namespace tvm::xrtest {

namespace {

// sRGB first: what a compositor prefers and what the presenter is to pick when offered.
const int64_t kFormats[] = {GL_SRGB8_ALPHA8, GL_RGBA8, GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT24,
                            GL_DEPTH_COMPONENT32};

// The application's GL state as it was: a runtime must not change it behind its back (VTK
// caches its state).
struct KeepBindings {
  GLint texture = 0, packAlignment = 4;
  KeepBindings() {
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &texture);
    glGetIntegerv(GL_PACK_ALIGNMENT, &packAlignment);
  }
  ~KeepBindings() {
    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(texture));
    glPixelStorei(GL_PACK_ALIGNMENT, packAlignment);
  }
};

bool isDepth(int64_t format) {
  return format == GL_DEPTH_COMPONENT32F || format == GL_DEPTH_COMPONENT24 ||
         format == GL_DEPTH_COMPONENT32;
}

XrResult enumerateFormats(XrSession, uint32_t capacity, uint32_t* count, int64_t* formats) {
  *count = static_cast<uint32_t>(std::size(kFormats));
  if (capacity == 0) return XR_SUCCESS;
  if (capacity < *count) return XR_ERROR_SIZE_INSUFFICIENT;
  std::copy(std::begin(kFormats), std::end(kFormats), formats);
  return XR_SUCCESS;
}

XrResult createSwapchain(XrSession, const XrSwapchainCreateInfo* info, XrSwapchain* handle) {
  if (!contextCurrent()) return XR_ERROR_GRAPHICS_DEVICE_INVALID;
  if (std::find(std::begin(kFormats), std::end(kFormats), info->format) == std::end(kFormats))
    return XR_ERROR_SWAPCHAIN_FORMAT_UNSUPPORTED;
  if (info->arraySize != 1 || info->faceCount != 1 || info->mipCount != 1 ||
      info->sampleCount != 1 || info->width == 0 || info->height == 0)
    return XR_ERROR_VALIDATION_FAILURE;
  const KeepBindings keep;
  auto s = std::make_unique<Swapchain>();
  s->format = info->format;
  s->width = info->width;
  s->height = info->height;
  s->usage = info->usageFlags;
  s->images.resize(3);
  glGenTextures(3, s->images.data());
  const bool depth = isDepth(info->format);
  for (GLuint image : s->images) {
    glBindTexture(GL_TEXTURE_2D, image);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(info->format), info->width, info->height, 0,
                 depth ? GL_DEPTH_COMPONENT : GL_RGBA, depth ? GL_FLOAT : GL_UNSIGNED_BYTE,
                 nullptr);
  }
  *handle = reinterpret_cast<XrSwapchain>(s.get());
  runtime().swapchains.push_back(std::move(s));
  return XR_SUCCESS;
}

XrResult destroySwapchain(XrSwapchain handle) {
  auto& all = runtime().swapchains;
  for (auto it = all.begin(); it != all.end(); ++it) {
    if (reinterpret_cast<XrSwapchain>(it->get()) != handle) continue;
    if (contextCurrent())
      glDeleteTextures(static_cast<GLsizei>((*it)->images.size()), (*it)->images.data());
    all.erase(it);
    return XR_SUCCESS;
  }
  return XR_ERROR_HANDLE_INVALID;
}

XrResult enumerateImages(XrSwapchain handle, uint32_t capacity, uint32_t* count,
                         XrSwapchainImageBaseHeader* images) {
  Swapchain* s = findSwapchain(handle);
  if (!s) return XR_ERROR_HANDLE_INVALID;
  *count = static_cast<uint32_t>(s->images.size());
  if (capacity == 0) return XR_SUCCESS;
  if (capacity < *count) return XR_ERROR_SIZE_INSUFFICIENT;
  auto* gl = reinterpret_cast<XrSwapchainImageOpenGLKHR*>(images);
  for (uint32_t i = 0; i < *count; ++i) {
    if (gl[i].type != XR_TYPE_SWAPCHAIN_IMAGE_OPENGL_KHR) return XR_ERROR_VALIDATION_FAILURE;
    gl[i].image = s->images[i];
  }
  return XR_SUCCESS;
}

XrResult acquire(XrSwapchain handle, const XrSwapchainImageAcquireInfo*, uint32_t* index) {
  Swapchain* s = findSwapchain(handle);
  if (!s) return XR_ERROR_HANDLE_INVALID;
  if (s->acquired >= 0) return XR_ERROR_CALL_ORDER_INVALID;
  s->acquired = static_cast<int>(s->next);
  s->next = (s->next + 1) % s->images.size();
  *index = static_cast<uint32_t>(s->acquired);
  return XR_SUCCESS;
}

XrResult wait(XrSwapchain handle, const XrSwapchainImageWaitInfo*) {
  Swapchain* s = findSwapchain(handle);
  if (!s) return XR_ERROR_HANDLE_INVALID;
  if (s->acquired < 0 || s->waited >= 0) return XR_ERROR_CALL_ORDER_INVALID;
  s->waited = s->acquired;
  return XR_SUCCESS;
}

XrResult release(XrSwapchain handle, const XrSwapchainImageReleaseInfo*) {
  Swapchain* s = findSwapchain(handle);
  if (!s) return XR_ERROR_HANDLE_INVALID;
  if (s->waited < 0) return XR_ERROR_CALL_ORDER_INVALID;
  if (!contextCurrent()) return XR_ERROR_GRAPHICS_DEVICE_INVALID;
  s->released = s->waited;
  s->acquired = s->waited = -1;
  return XR_SUCCESS;
}

}  // namespace

Swapchain* findSwapchain(XrSwapchain handle) {
  for (auto& s : runtime().swapchains)
    if (reinterpret_cast<XrSwapchain>(s.get()) == handle) return s.get();
  return nullptr;
}

void writeImage(const Swapchain& s, uint32_t, const std::string& name) {
  const std::string& dir = runtime().outputDir;
  if (dir.empty()) return;
  const int w = static_cast<int>(s.width), h = static_cast<int>(s.height);
  const KeepBindings keep;
  glFinish();
  glBindTexture(GL_TEXTURE_2D, s.images[s.released]);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  FILE* out = nullptr;
  if (isDepth(s.format)) {
    std::vector<uint16_t> depth(static_cast<size_t>(w) * h);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, depth.data());
    out = std::fopen((dir + "/" + name + ".pgm").c_str(), "wb");
    if (!out) return;
    std::fprintf(out, "P5\n%d %d\n65535\n", w, h);
    for (int y = h - 1; y >= 0; --y)  // GL's rows go up; the file's go down
      for (int x = 0; x < w; ++x) {
        const uint16_t v = depth[static_cast<size_t>(y) * w + x];
        const unsigned char be[2] = {static_cast<unsigned char>(v >> 8),
                                     static_cast<unsigned char>(v & 0xff)};
        std::fwrite(be, 1, 2, out);
      }
  } else {
    std::vector<unsigned char> rgb(static_cast<size_t>(w) * h * 3);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
    out = std::fopen((dir + "/" + name + ".ppm").c_str(), "wb");
    if (!out) return;
    std::fprintf(out, "P6\n%d %d\n255\n", w, h);
    for (int y = h - 1; y >= 0; --y)
      std::fwrite(rgb.data() + static_cast<size_t>(y) * w * 3, 1, static_cast<size_t>(w) * 3, out);
  }
  std::fclose(out);
}

PFN_xrEnumerateSwapchainFormats xrEnumerateSwapchainFormats_impl = enumerateFormats;
PFN_xrCreateSwapchain xrCreateSwapchain_impl = createSwapchain;
PFN_xrDestroySwapchain xrDestroySwapchain_impl = destroySwapchain;
PFN_xrEnumerateSwapchainImages xrEnumerateSwapchainImages_impl = enumerateImages;
PFN_xrAcquireSwapchainImage xrAcquireSwapchainImage_impl = acquire;
PFN_xrWaitSwapchainImage xrWaitSwapchainImage_impl = wait;
PFN_xrReleaseSwapchainImage xrReleaseSwapchainImage_impl = release;

}  // namespace tvm::xrtest
