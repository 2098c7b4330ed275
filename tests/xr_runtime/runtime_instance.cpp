// The loader's entry (negotiation, xrGetInstanceProcAddr) and the instance and system calls.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "loader_negotiation.h"
#include "test_runtime.h"

namespace tvm::xrtest {

Runtime& runtime() {
  static Runtime r;
  return r;
}

int frameAt(XrTime time) {
  return static_cast<int>((time - kFirstDisplay) / kFramePeriod);
}

XrPosef toXr(const ScriptPose& p) {
  XrPosef x;
  x.orientation = {p.orientation.x(), p.orientation.y(), p.orientation.z(), p.orientation.w()};
  x.position = {p.position.x(), p.position.y(), p.position.z()};
  return x;
}

ScriptPose fromXr(const XrPosef& x) {
  ScriptPose p;
  p.orientation =
      Eigen::Quaternionf(x.orientation.w, x.orientation.x, x.orientation.y, x.orientation.z);
  p.position = {x.position.x, x.position.y, x.position.z};
  return p;
}

bool contextCurrent() {
  return runtime().session && glXGetCurrentContext() == runtime().binding.glxContext;
}

void logLine(const std::string& file, const std::string& line) {
  if (runtime().outputDir.empty()) return;
  std::ofstream(runtime().outputDir + "/" + file, std::ios::app) << line << "\n";
}

namespace {

constexpr XrSystemId kSystem = 42;
const char* const kExtensions[] = {XR_KHR_OPENGL_ENABLE_EXTENSION_NAME,
                                   XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME};

XrInstance instanceHandle() {
  return reinterpret_cast<XrInstance>(&runtime());
}

XrResult enumerateExtensions(const char* layer, uint32_t capacity, uint32_t* count,
                             XrExtensionProperties* properties) {
  if (layer) return XR_ERROR_API_LAYER_NOT_PRESENT;
  *count = 2;
  if (capacity == 0) return XR_SUCCESS;
  if (capacity < 2) return XR_ERROR_SIZE_INSUFFICIENT;
  for (uint32_t i = 0; i < 2; ++i) {
    std::snprintf(properties[i].extensionName, XR_MAX_EXTENSION_NAME_SIZE, "%s", kExtensions[i]);
    properties[i].extensionVersion = 1;
  }
  return XR_SUCCESS;
}

XrResult createInstance(const XrInstanceCreateInfo* info, XrInstance* instance) {
  Runtime& r = runtime();
  if (r.instance) return XR_ERROR_LIMIT_REACHED;
  bool gl = false;
  for (uint32_t i = 0; i < info->enabledExtensionCount; ++i) {
    const char* name = info->enabledExtensionNames[i];
    bool known = false;
    for (const char* e : kExtensions)
      known = known || std::strcmp(name, e) == 0;
    if (!known) return XR_ERROR_EXTENSION_NOT_PRESENT;
    gl = gl || std::strcmp(name, XR_KHR_OPENGL_ENABLE_EXTENSION_NAME) == 0;
  }
  if (!gl) return XR_ERROR_INITIALIZATION_FAILED;  // this runtime renders nothing else
  try {
    r = Runtime{};
    r.script = readScript();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return XR_ERROR_INITIALIZATION_FAILED;
  }
  if (const char* out = std::getenv("TVM_XR_TEST_OUTPUT")) r.outputDir = out;
  r.instance = true;
  *instance = instanceHandle();
  return XR_SUCCESS;
}

XrResult destroyInstance(XrInstance) {
  runtime().instance = false;
  return XR_SUCCESS;
}

XrResult getInstanceProperties(XrInstance, XrInstanceProperties* p) {
  p->runtimeVersion = XR_MAKE_VERSION(0, 1, 0);
  std::snprintf(p->runtimeName, XR_MAX_RUNTIME_NAME_SIZE, "TVM Studio test runtime");
  return XR_SUCCESS;
}

XrResult getSystem(XrInstance, const XrSystemGetInfo* info, XrSystemId* system) {
  if (info->formFactor != XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY)
    return XR_ERROR_FORM_FACTOR_UNSUPPORTED;
  *system = kSystem;
  return XR_SUCCESS;
}

XrResult getSystemProperties(XrInstance, XrSystemId system, XrSystemProperties* p) {
  if (system != kSystem) return XR_ERROR_SYSTEM_INVALID;
  p->systemId = kSystem;
  p->vendorId = 0;
  std::snprintf(p->systemName, XR_MAX_SYSTEM_NAME_SIZE, "Scripted headset");
  p->graphicsProperties = {runtime().script.width, runtime().script.height, 1};
  p->trackingProperties = {XR_TRUE, XR_TRUE};
  return XR_SUCCESS;
}

XrResult enumerateViewConfigurations(XrInstance, XrSystemId, uint32_t capacity, uint32_t* count,
                                     XrViewConfigurationType* types) {
  *count = 1;
  if (capacity >= 1) types[0] = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
  return XR_SUCCESS;
}

XrResult getViewConfigurationProperties(XrInstance, XrSystemId, XrViewConfigurationType type,
                                        XrViewConfigurationProperties* p) {
  if (type != XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO)
    return XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED;
  p->viewConfigurationType = type;
  p->fovMutable = XR_FALSE;
  return XR_SUCCESS;
}

XrResult enumerateViewConfigurationViews(XrInstance, XrSystemId, XrViewConfigurationType type,
                                         uint32_t capacity, uint32_t* count,
                                         XrViewConfigurationView* views) {
  if (type != XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO)
    return XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED;
  *count = 2;
  if (capacity == 0) return XR_SUCCESS;
  if (capacity < 2) return XR_ERROR_SIZE_INSUFFICIENT;
  const Script& s = runtime().script;
  for (int i = 0; i < 2; ++i) {
    views[i].recommendedImageRectWidth = views[i].maxImageRectWidth = s.width;
    views[i].recommendedImageRectHeight = views[i].maxImageRectHeight = s.height;
    views[i].recommendedSwapchainSampleCount = views[i].maxSwapchainSampleCount = 1;
  }
  return XR_SUCCESS;
}

XrResult enumerateBlendModes(XrInstance, XrSystemId, XrViewConfigurationType, uint32_t capacity,
                             uint32_t* count, XrEnvironmentBlendMode* modes) {
  *count = 1;
  if (capacity >= 1) modes[0] = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
  return XR_SUCCESS;
}

XrResult graphicsRequirements(XrInstance, XrSystemId, XrGraphicsRequirementsOpenGLKHR* g) {
  g->minApiVersionSupported = XR_MAKE_VERSION(3, 2, 0);
  g->maxApiVersionSupported = XR_MAKE_VERSION(4, 6, 0);
  runtime().graphicsRequirementsAsked = true;
  return XR_SUCCESS;
}

XrResult resultToString(XrInstance, XrResult value, char buffer[XR_MAX_RESULT_STRING_SIZE]) {
  std::snprintf(buffer, XR_MAX_RESULT_STRING_SIZE, "XR_RESULT_%d", static_cast<int>(value));
  return XR_SUCCESS;
}

XrResult structureTypeToString(XrInstance, XrStructureType value,
                               char buffer[XR_MAX_STRUCTURE_NAME_SIZE]) {
  std::snprintf(buffer, XR_MAX_STRUCTURE_NAME_SIZE, "XR_TYPE_%d", static_cast<int>(value));
  return XR_SUCCESS;
}

XrResult getInstanceProcAddr(XrInstance instance, const char* name, PFN_xrVoidFunction* function);

struct Entry {
  const char* name;
  PFN_xrVoidFunction function;
};

#define TVM_XR_ENTRY(name) {#name, reinterpret_cast<PFN_xrVoidFunction>(name##_impl)},
const std::vector<Entry>& entries() {
  static const std::vector<Entry> table = [] {
    std::vector<Entry> t = {
        {"xrGetInstanceProcAddr", reinterpret_cast<PFN_xrVoidFunction>(getInstanceProcAddr)},
        {"xrEnumerateInstanceExtensionProperties",
         reinterpret_cast<PFN_xrVoidFunction>(enumerateExtensions)},
        {"xrCreateInstance", reinterpret_cast<PFN_xrVoidFunction>(createInstance)},
        {"xrDestroyInstance", reinterpret_cast<PFN_xrVoidFunction>(destroyInstance)},
        {"xrGetInstanceProperties", reinterpret_cast<PFN_xrVoidFunction>(getInstanceProperties)},
        {"xrGetSystem", reinterpret_cast<PFN_xrVoidFunction>(getSystem)},
        {"xrGetSystemProperties", reinterpret_cast<PFN_xrVoidFunction>(getSystemProperties)},
        {"xrEnumerateViewConfigurations",
         reinterpret_cast<PFN_xrVoidFunction>(enumerateViewConfigurations)},
        {"xrGetViewConfigurationProperties",
         reinterpret_cast<PFN_xrVoidFunction>(getViewConfigurationProperties)},
        {"xrEnumerateViewConfigurationViews",
         reinterpret_cast<PFN_xrVoidFunction>(enumerateViewConfigurationViews)},
        {"xrEnumerateEnvironmentBlendModes",
         reinterpret_cast<PFN_xrVoidFunction>(enumerateBlendModes)},
        {"xrGetOpenGLGraphicsRequirementsKHR",
         reinterpret_cast<PFN_xrVoidFunction>(graphicsRequirements)},
        {"xrResultToString", reinterpret_cast<PFN_xrVoidFunction>(resultToString)},
        {"xrStructureTypeToString", reinterpret_cast<PFN_xrVoidFunction>(structureTypeToString)},
        TVM_XR_SESSION_FUNCTIONS(TVM_XR_ENTRY) TVM_XR_SWAPCHAIN_FUNCTIONS(TVM_XR_ENTRY)
            TVM_XR_INPUT_FUNCTIONS(TVM_XR_ENTRY)};
    return t;
  }();
  return table;
}
#undef TVM_XR_ENTRY

XrResult getInstanceProcAddr(XrInstance instance, const char* name, PFN_xrVoidFunction* function) {
  *function = nullptr;
  // Before an instance exists only the global functions are to be had.
  const bool global = std::strcmp(name, "xrEnumerateInstanceExtensionProperties") == 0 ||
                      std::strcmp(name, "xrCreateInstance") == 0 ||
                      std::strcmp(name, "xrEnumerateApiLayerProperties") == 0;
  if (instance == XR_NULL_HANDLE && !global) return XR_ERROR_HANDLE_INVALID;
  for (const Entry& e : entries())
    if (std::strcmp(e.name, name) == 0) {
      *function = e.function;
      return XR_SUCCESS;
    }
  return XR_ERROR_FUNCTION_UNSUPPORTED;
}

}  // namespace

}  // namespace tvm::xrtest

extern "C" __attribute__((visibility("default"))) XRAPI_ATTR XrResult XRAPI_CALL
xrNegotiateLoaderRuntimeInterface(const XrNegotiateLoaderInfo* loaderInfo,
                                  XrNegotiateRuntimeRequest* request) {
  if (!loaderInfo || !request || loaderInfo->structType != XR_LOADER_INTERFACE_STRUCT_LOADER_INFO ||
      loaderInfo->structVersion != XR_LOADER_INFO_STRUCT_VERSION ||
      loaderInfo->structSize != sizeof(XrNegotiateLoaderInfo) ||
      request->structType != XR_LOADER_INTERFACE_STRUCT_RUNTIME_REQUEST ||
      request->structVersion != XR_RUNTIME_INFO_STRUCT_VERSION ||
      request->structSize != sizeof(XrNegotiateRuntimeRequest))
    return XR_ERROR_INITIALIZATION_FAILED;
  if (loaderInfo->minInterfaceVersion > XR_CURRENT_LOADER_RUNTIME_VERSION ||
      loaderInfo->maxInterfaceVersion < XR_CURRENT_LOADER_RUNTIME_VERSION ||
      XR_VERSION_MAJOR(loaderInfo->maxApiVersion) < 1 ||
      XR_VERSION_MAJOR(loaderInfo->minApiVersion) > 1)
    return XR_ERROR_INITIALIZATION_FAILED;
  request->runtimeInterfaceVersion = XR_CURRENT_LOADER_RUNTIME_VERSION;
  request->runtimeApiVersion = XR_CURRENT_API_VERSION;
  request->getInstanceProcAddr = tvm::xrtest::getInstanceProcAddr;
  return XR_SUCCESS;
}
