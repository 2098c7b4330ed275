// The test runtime through the real loader: the manifest is found via XR_RUNTIME_JSON, the
// negotiation succeeds and the instance is the test runtime's, under the validation layer.
#include <gtest/gtest.h>
#include <openxr/openxr.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

TEST(XrTestRuntime, TheLoaderNegotiatesWithItUnderTheValidationLayer) {
  setenv("XR_RUNTIME_JSON", TVM_XR_TEST_RUNTIME_JSON, 1);
  setenv("XR_ENABLE_API_LAYERS", "XR_APILAYER_LUNARG_core_validation", 1);
  const char* extensions[] = {"XR_KHR_opengl_enable"};
  XrInstanceCreateInfo info{};
  info.type = XR_TYPE_INSTANCE_CREATE_INFO;
  std::snprintf(info.applicationInfo.applicationName, XR_MAX_APPLICATION_NAME_SIZE, "test");
  info.applicationInfo.apiVersion = XR_CURRENT_API_VERSION;
  info.enabledExtensionCount = 1;
  info.enabledExtensionNames = extensions;
  XrInstance instance = XR_NULL_HANDLE;
  ASSERT_EQ(xrCreateInstance(&info, &instance), XR_SUCCESS);
  XrInstanceProperties properties{};
  properties.type = XR_TYPE_INSTANCE_PROPERTIES;
  ASSERT_EQ(xrGetInstanceProperties(instance, &properties), XR_SUCCESS);
  EXPECT_EQ(std::string(properties.runtimeName), "TVM Studio test runtime");
  XrSystemGetInfo system{};
  system.type = XR_TYPE_SYSTEM_GET_INFO;
  system.formFactor = XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY;
  XrSystemId id = XR_NULL_SYSTEM_ID;
  EXPECT_EQ(xrGetSystem(instance, &system, &id), XR_SUCCESS);
  EXPECT_NE(id, XR_NULL_SYSTEM_ID);
  EXPECT_EQ(xrDestroyInstance(instance), XR_SUCCESS);
}

}  // namespace
