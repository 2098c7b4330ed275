#pragma once
// The Xlib/GLX graphics binding of the GL context current on this thread (the viewport's:
// VTK renders into a context Qt owns, so the binding is read back from GLX rather than from
// the vtkRenderWindow, which only borrows it). Kept apart so Xlib's macros stay in one file.
#include <openxr/openxr.h>

#include <cstdint>

namespace tvm {

struct GlxBinding {
  void* display = nullptr;  // Display*
  uint32_t visualId = 0;
  void* fbConfig = nullptr;  // GLXFBConfig
  unsigned long drawable = 0;
  void* context = nullptr;  // GLXContext
};

// Throws Error when no GLX context is current (e.g. Qt runs on EGL or Wayland).
GlxBinding currentGlxBinding();
// xrCreateSession with the Xlib/GLX binding of the current context (throws Error / XrError).
XrSession createGlxSession(XrInstance instance, XrSystemId system);

}  // namespace tvm
