#include "widgets/xr/xr_gl_binding.h"

#include <GL/glx.h>
#define XR_USE_PLATFORM_XLIB
#define XR_USE_GRAPHICS_API_OPENGL
#include <openxr/openxr.h>
#include <openxr/openxr_platform.h>

#include "widgets/xr/xr_error.h"

namespace tvm {

GlxBinding currentGlxBinding() {
  GlxBinding b;
  Display* display = glXGetCurrentDisplay();
  GLXContext context = glXGetCurrentContext();
  if (!display || !context)
    throw Error(
        "VR mode needs the viewport's OpenGL context through GLX (X11); none is current. Run "
        "under X11 with QT_XCB_GL_INTEGRATION=xcb_glx.");
  int id = 0, screen = 0;
  glXQueryContext(display, context, GLX_FBCONFIG_ID, &id);
  glXQueryContext(display, context, GLX_SCREEN, &screen);
  const int wanted[] = {GLX_FBCONFIG_ID, id, None};
  int count = 0;
  GLXFBConfig* configs = glXChooseFBConfig(display, screen, wanted, &count);
  if (configs && count > 0) {
    b.fbConfig = configs[0];
    int visual = 0;
    glXGetFBConfigAttrib(display, configs[0], GLX_VISUAL_ID, &visual);
    b.visualId = static_cast<uint32_t>(visual);
  }
  if (configs) XFree(configs);
  b.display = display;
  b.drawable = glXGetCurrentDrawable();
  b.context = context;
  return b;
}

XrSession createGlxSession(XrInstance instance, XrSystemId system) {
  const GlxBinding b = currentGlxBinding();
  XrGraphicsBindingOpenGLXlibKHR binding{};
  XrGraphicsBindingOpenGLXlibKHR* x = &binding;
  x->type = XR_TYPE_GRAPHICS_BINDING_OPENGL_XLIB_KHR;
  x->next = nullptr;
  x->xDisplay = static_cast<Display*>(b.display);
  x->visualid = b.visualId;
  x->glxFBConfig = static_cast<GLXFBConfig>(b.fbConfig);
  x->glxDrawable = b.drawable;
  x->glxContext = static_cast<GLXContext>(b.context);
  XrSessionCreateInfo info{};
  info.type = XR_TYPE_SESSION_CREATE_INFO;
  info.next = &binding;
  info.systemId = system;
  XrSession session = XR_NULL_HANDLE;
  check(instance, xrCreateSession(instance, &info, &session), "xrCreateSession");
  return session;
}

}  // namespace tvm
