#include "widgets/xr/xr_connection.h"

#define XR_USE_GRAPHICS_API_OPENGL
#include <openxr/openxr_platform.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace tvm {

namespace {

std::vector<std::string> offeredExtensions() {
  uint32_t count = 0;
  const XrResult result = xrEnumerateInstanceExtensionProperties(nullptr, 0, &count, nullptr);
  if (XR_FAILED(result))
    throw XrUnavailable(noRuntimeMessage("the OpenXR loader found no runtime (" +
                                         resultName(XR_NULL_HANDLE, result) + ")"));
  std::vector<XrExtensionProperties> p(count);
  for (auto& e : p)
    e.type = XR_TYPE_EXTENSION_PROPERTIES, e.next = nullptr;
  check(XR_NULL_HANDLE, xrEnumerateInstanceExtensionProperties(nullptr, count, &count, p.data()),
        "xrEnumerateInstanceExtensionProperties");
  std::vector<std::string> names;
  for (const auto& e : p)
    names.emplace_back(e.extensionName);
  return names;
}

XRAPI_ATTR XrBool32 XRAPI_CALL onDebugMessage(XrDebugUtilsMessageSeverityFlagsEXT,
                                              XrDebugUtilsMessageTypeFlagsEXT,
                                              const XrDebugUtilsMessengerCallbackDataEXT* data,
                                              void*) {
  std::fprintf(stderr, "tvm-studio: OpenXR: %s: %s\n", data->functionName ? data->functionName : "",
               data->message ? data->message : "");
  return XR_FALSE;
}

}  // namespace

std::string noRuntimeMessage(const std::string& loaderSays) {
  const char* json = std::getenv("XR_RUNTIME_JSON");
  std::string where = json && *json
                          ? "XR_RUNTIME_JSON names " + std::string(json) + ", which does not load"
                          : "no active runtime is set (~/.config/openxr/1/active_runtime.json or "
                            "/etc/xdg/openxr/1/active_runtime.json), and XR_RUNTIME_JSON is unset";
  return "VR mode needs an OpenXR runtime: " + where + " (" + loaderSays +
         "). Install and start one — Monado (monado.freedesktop.org) or SteamVR — or "
         "point XR_RUNTIME_JSON at a runtime's manifest JSON. The desktop goes on.";
}

XrConnection::XrConnection() {
  const std::vector<std::string> offered = offeredExtensions();
  createInstance(offered);
  try {
    findSystem();
    if (debugUtils_) createMessenger();
  } catch (...) {
    xrDestroyInstance(instance_);
    throw;
  }
}

XrConnection::~XrConnection() {
  if (messenger_ != XR_NULL_HANDLE) {
    auto destroy = function<PFN_xrDestroyDebugUtilsMessengerEXT>("xrDestroyDebugUtilsMessengerEXT");
    destroy(messenger_);
  }
  if (instance_ != XR_NULL_HANDLE) xrDestroyInstance(instance_);
}

void XrConnection::createInstance(const std::vector<std::string>& offered) {
  const auto has = [&](const char* name) {
    return std::find(offered.begin(), offered.end(), name) != offered.end();
  };
  if (!has(XR_KHR_OPENGL_ENABLE_EXTENSION_NAME))
    throw XrUnavailable("VR mode: the OpenXR runtime offers no " +
                        std::string(XR_KHR_OPENGL_ENABLE_EXTENSION_NAME) +
                        " (OpenGL rendering), which this viewport needs.");
  std::vector<const char*> enabled = {XR_KHR_OPENGL_ENABLE_EXTENSION_NAME};
  debugUtils_ = has(XR_EXT_DEBUG_UTILS_EXTENSION_NAME);
  depthLayers_ = has(XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME);
  if (debugUtils_) enabled.push_back(XR_EXT_DEBUG_UTILS_EXTENSION_NAME);
  if (depthLayers_) enabled.push_back(XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME);

  XrInstanceCreateInfo info{};
  info.type = XR_TYPE_INSTANCE_CREATE_INFO;
  std::snprintf(info.applicationInfo.applicationName, XR_MAX_APPLICATION_NAME_SIZE, "TVM Studio");
  std::snprintf(info.applicationInfo.engineName, XR_MAX_ENGINE_NAME_SIZE, "VTK");
  info.applicationInfo.applicationVersion = 1;
  info.applicationInfo.apiVersion = XR_MAKE_VERSION(1, 0, 0);
  info.enabledExtensionCount = static_cast<uint32_t>(enabled.size());
  info.enabledExtensionNames = enabled.data();
  const XrResult result = xrCreateInstance(&info, &instance_);
  if (XR_FAILED(result))
    throw XrUnavailable(
        noRuntimeMessage("xrCreateInstance: " + resultName(XR_NULL_HANDLE, result)));
  XrInstanceProperties properties{};
  properties.type = XR_TYPE_INSTANCE_PROPERTIES;
  check(instance_, xrGetInstanceProperties(instance_, &properties), "xrGetInstanceProperties");
  runtimeName_ = properties.runtimeName;
}

void XrConnection::findSystem() {
  XrSystemGetInfo get{};
  get.type = XR_TYPE_SYSTEM_GET_INFO;
  get.formFactor = XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY;
  const XrResult result = xrGetSystem(instance_, &get, &system_);
  if (result == XR_ERROR_FORM_FACTOR_UNAVAILABLE)
    throw XrUnavailable("VR mode: the OpenXR runtime " + runtimeName_ +
                        " has no headset connected (or it is asleep).");
  check(instance_, result, "xrGetSystem");
  XrSystemProperties properties{};
  properties.type = XR_TYPE_SYSTEM_PROPERTIES;
  check(instance_, xrGetSystemProperties(instance_, system_, &properties), "xrGetSystemProperties");
  systemName_ = properties.systemName;

  uint32_t count = 0;
  const XrViewConfigurationType stereo = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
  check(instance_,
        xrEnumerateViewConfigurationViews(instance_, system_, stereo, 0, &count, nullptr),
        "xrEnumerateViewConfigurationViews");
  views_.assign(
      count, XrViewConfigurationView{XR_TYPE_VIEW_CONFIGURATION_VIEW, nullptr, 0, 0, 0, 0, 0, 0});
  check(instance_,
        xrEnumerateViewConfigurationViews(instance_, system_, stereo, count, &count, views_.data()),
        "xrEnumerateViewConfigurationViews");

  // Asked before the session, as XR_KHR_opengl_enable requires.
  auto requirements =
      function<PFN_xrGetOpenGLGraphicsRequirementsKHR>("xrGetOpenGLGraphicsRequirementsKHR");
  XrGraphicsRequirementsOpenGLKHR gl{};
  gl.type = XR_TYPE_GRAPHICS_REQUIREMENTS_OPENGL_KHR;
  check(instance_, requirements(instance_, system_, &gl), "xrGetOpenGLGraphicsRequirementsKHR");
  minGl_ = gl.minApiVersionSupported;
}

void XrConnection::checkGraphicsRequirements(int major, int minor) const {
  const XrVersion have = XR_MAKE_VERSION(major, minor, 0);
  if (have < minGl_)
    throw Error("VR mode: the runtime " + runtimeName_ + " needs OpenGL " +
                std::to_string(XR_VERSION_MAJOR(minGl_)) + "." +
                std::to_string(XR_VERSION_MINOR(minGl_)) + ", the viewport has " +
                std::to_string(major) + "." + std::to_string(minor));
}

void XrConnection::createMessenger() {
  auto create = function<PFN_xrCreateDebugUtilsMessengerEXT>("xrCreateDebugUtilsMessengerEXT");
  XrDebugUtilsMessengerCreateInfoEXT info{};
  info.type = XR_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT;
  info.messageSeverities = XR_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                           XR_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  info.messageTypes = XR_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                      XR_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                      XR_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT |
                      XR_DEBUG_UTILS_MESSAGE_TYPE_CONFORMANCE_BIT_EXT;
  info.userCallback = onDebugMessage;
  check(instance_, create(instance_, &info, &messenger_), "xrCreateDebugUtilsMessengerEXT");
}

}  // namespace tvm
