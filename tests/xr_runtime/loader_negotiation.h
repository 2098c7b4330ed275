#pragma once
// The loader ↔ runtime negotiation of the OpenXR loader specification ("Runtime Interface
// Negotiation"). Debian's 1.0.20 headers do not ship these declarations (the SDK keeps them
// in its loader sources), so they are declared here from the specification: the loader
// fills an XrNegotiateLoaderInfo with the interface and API versions it supports and calls
// the runtime's exported xrNegotiateLoaderRuntimeInterface, which answers with the versions
// it picks and its xrGetInstanceProcAddr.
#include <openxr/openxr.h>

#include <cstddef>
#include <cstdint>

extern "C" {

typedef enum XrLoaderInterfaceStructs {
  XR_LOADER_INTERFACE_STRUCT_UNINTIALIZED = 0,
  XR_LOADER_INTERFACE_STRUCT_LOADER_INFO,
  XR_LOADER_INTERFACE_STRUCT_API_LAYER_REQUEST,
  XR_LOADER_INTERFACE_STRUCT_RUNTIME_REQUEST,
  XR_LOADER_INTERFACE_STRUCT_API_LAYER_CREATE_INFO,
  XR_LOADER_INTERFACE_STRUCT_API_LAYER_NEXT_INFO,
} XrLoaderInterfaceStructs;

#define XR_LOADER_INFO_STRUCT_VERSION 1
typedef struct XrNegotiateLoaderInfo {
  XrLoaderInterfaceStructs structType;  // XR_LOADER_INTERFACE_STRUCT_LOADER_INFO
  uint32_t structVersion;               // XR_LOADER_INFO_STRUCT_VERSION
  size_t structSize;                    // sizeof(XrNegotiateLoaderInfo)
  uint32_t minInterfaceVersion;
  uint32_t maxInterfaceVersion;
  XrVersion minApiVersion;
  XrVersion maxApiVersion;
} XrNegotiateLoaderInfo;

#define XR_CURRENT_LOADER_RUNTIME_VERSION 1
#define XR_RUNTIME_INFO_STRUCT_VERSION 1
typedef struct XrNegotiateRuntimeRequest {
  XrLoaderInterfaceStructs structType;            // XR_LOADER_INTERFACE_STRUCT_RUNTIME_REQUEST
  uint32_t structVersion;                         // XR_RUNTIME_INFO_STRUCT_VERSION
  size_t structSize;                              // sizeof(XrNegotiateRuntimeRequest)
  uint32_t runtimeInterfaceVersion;               // out
  XrVersion runtimeApiVersion;                    // out
  PFN_xrGetInstanceProcAddr getInstanceProcAddr;  // out
} XrNegotiateRuntimeRequest;

// Exported by the runtime library; the only symbol the loader looks up in it.
XRAPI_ATTR XrResult XRAPI_CALL xrNegotiateLoaderRuntimeInterface(
    const XrNegotiateLoaderInfo* loaderInfo, XrNegotiateRuntimeRequest* runtimeRequest);
}
