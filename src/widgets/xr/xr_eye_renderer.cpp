#include "widgets/xr/xr_eye_renderer.h"

#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkMatrix4x4.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include "widgets/vtk_viewport.h"

namespace tvm {

XrEyeRenderer::XrEyeRenderer(VtkViewport* viewport) : viewport_(viewport) {
  camera_->UseExplicitProjectionTransformMatrixOn();
}

void XrEyeRenderer::render(const EyeCamera& eye, int width, int height) {
  vtkRenderer* renderer = viewport_->renderer();
  vtkGenericOpenGLRenderWindow* window = viewport_->renderWindow();
  const Eigen::Vector3d focal = eye.position + eye.direction;
  camera_->SetPosition(eye.position.data());
  camera_->SetFocalPoint(focal.data());
  camera_->SetViewUp(eye.up.data());
  vtkNew<vtkMatrix4x4> projection;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      projection->SetElement(r, c, eye.projection(r, c));
  camera_->SetExplicitProjectionTransformMatrix(projection);

  const vtkSmartPointer<vtkCamera> desktop = renderer->GetActiveCamera();
  const int* size = window->GetSize();
  const int desktopWidth = size[0], desktopHeight = size[1];
  renderer->SetActiveCamera(camera_);
  window->SetSize(width, height);
  // VTK renders into its own framebuffer and blits it to the one bound now: the eye's.
  window->SetReadyForRendering(true);
  window->Render();
  window->SetReadyForRendering(false);
  window->SetSize(desktopWidth, desktopHeight);
  renderer->SetActiveCamera(desktop);
}

}  // namespace tvm
