#pragma once
// OpenXR failures as the project's one error type, with the call and the result's name.
#include <openxr/openxr.h>

#include <string>

#include "pipeline/model/error.h"

namespace tvm {

class XrError : public Error {
 public:
  XrError(const std::string& message, XrResult result) : Error(message), result_(result) {}
  XrResult result() const { return result_; }

 private:
  XrResult result_;
};

// "XR_ERROR_SESSION_LOST" (the instance's own names when there is one, else the number).
std::string resultName(XrInstance instance, XrResult result);
// Throws XrError("<what>: <result>") when `result` failed; returns it otherwise (a success
// code such as XR_SESSION_LOSS_PENDING is the caller's to look at).
XrResult check(XrInstance instance, XrResult result, const char* what);

}  // namespace tvm
