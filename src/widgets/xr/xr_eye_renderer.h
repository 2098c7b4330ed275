#pragma once
// Draws the viewport's own renderer (the same actors: mesh, centers, brush, selection) once
// per eye into the framebuffer bound for that eye, with a camera from the eye's pose and FOV,
// and gives the desktop its camera and size back afterwards — the desktop window stays a
// mirror with a camera of its own.
#include <vtkCamera.h>
#include <vtkNew.h>

#include <cstdint>

#include "widgets/xr/xr_view_math.h"

namespace tvm {

class VtkViewport;

class XrEyeRenderer {
 public:
  explicit XrEyeRenderer(VtkViewport* viewport);
  // The viewport's context must be current and the eye's framebuffer bound for drawing.
  // With `copyDepth`, VTK's depth is blitted into that framebuffer's depth attachment too
  // (VTK blits only colour to the current framebuffer); false when GL refused it.
  bool render(const EyeCamera& eye, int width, int height, bool copyDepth);
  // The GL internal format of VTK's depth buffer (to make depth swapchains of), 0 when it
  // has none or one with stencil, which no swapchain format matches.
  int64_t depthFormat() const;
  // The camera of the last eye drawn (for tests).
  vtkCamera* eyeCamera() const { return camera_; }

 private:
  VtkViewport* viewport_;
  vtkNew<vtkCamera> camera_;
};

}  // namespace tvm
