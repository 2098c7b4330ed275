#include "widgets/xr/xr_error.h"

namespace tvm {

std::string resultName(XrInstance instance, XrResult result) {
  char name[XR_MAX_RESULT_STRING_SIZE] = {};
  if (instance != XR_NULL_HANDLE && XR_SUCCEEDED(xrResultToString(instance, result, name)))
    return name;
  return "XrResult " + std::to_string(static_cast<int>(result));
}

XrResult check(XrInstance instance, XrResult result, const char* what) {
  if (XR_FAILED(result))
    throw XrError(std::string(what) + ": " + resultName(instance, result), result);
  return result;
}

}  // namespace tvm
