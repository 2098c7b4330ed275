#pragma once
// The runtime as VR mode finds it: an instance with XR_KHR_opengl_enable (XR_EXT_debug_utils
// and XR_KHR_composition_layer_depth when offered), the head-mounted system, its stereo
// views and the OpenGL version it requires. Construction throws XrUnavailable with a message
// for a person (which runtime is missing, where one comes from) when there is none.
#include <openxr/openxr.h>

#include <string>
#include <vector>

#include "widgets/xr/xr_error.h"

namespace tvm {

class XrUnavailable : public Error {
 public:
  using Error::Error;
};

class XrConnection {
 public:
  XrConnection();  // throws XrUnavailable or XrError
  ~XrConnection();
  XrConnection(const XrConnection&) = delete;
  XrConnection& operator=(const XrConnection&) = delete;

  XrInstance instance() const { return instance_; }
  XrSystemId systemId() const { return system_; }
  const std::string& runtimeName() const { return runtimeName_; }
  const std::string& systemName() const { return systemName_; }
  bool hasDepthLayers() const { return depthLayers_; }
  bool hasDebugUtils() const { return debugUtils_; }
  const std::vector<XrViewConfigurationView>& views() const { return views_; }
  // Throws Error when the current GL context is older than the runtime's minimum.
  void checkGraphicsRequirements(int glMajor, int glMinor) const;

  template <typename F>
  F function(const char* name) const {
    PFN_xrVoidFunction f = nullptr;
    check(instance_, xrGetInstanceProcAddr(instance_, name, &f), name);
    return reinterpret_cast<F>(f);
  }

 private:
  void createInstance(const std::vector<std::string>& offered);
  void findSystem();
  void createMessenger();

  XrInstance instance_ = XR_NULL_HANDLE;
  XrSystemId system_ = XR_NULL_SYSTEM_ID;
  XrDebugUtilsMessengerEXT messenger_ = XR_NULL_HANDLE;
  std::string runtimeName_, systemName_;
  bool depthLayers_ = false, debugUtils_ = false;
  std::vector<XrViewConfigurationView> views_;
  XrVersion minGl_ = 0;
};

// The message for a person when no runtime answers: which runtime the loader looked for.
std::string noRuntimeMessage(const std::string& loaderSays);

}  // namespace tvm
