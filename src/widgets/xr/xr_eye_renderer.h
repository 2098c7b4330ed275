#pragma once
// Draws the viewport's own renderer (the same actors: mesh, centers, brush, selection) once
// per eye into the framebuffer bound for that eye, with a camera from the eye's pose and FOV,
// and gives the desktop its camera and size back afterwards — the desktop window stays a
// mirror with a camera of its own.
#include <vtkCamera.h>
#include <vtkNew.h>

#include "widgets/xr/xr_view_math.h"

namespace tvm {

class VtkViewport;

class XrEyeRenderer {
 public:
  explicit XrEyeRenderer(VtkViewport* viewport);
  // The viewport's context must be current and the eye's framebuffer bound for drawing.
  void render(const EyeCamera& eye, int width, int height);
  // The camera of the last eye drawn (for tests).
  vtkCamera* eyeCamera() const { return camera_; }

 private:
  VtkViewport* viewport_;
  vtkNew<vtkCamera> camera_;
};

}  // namespace tvm
