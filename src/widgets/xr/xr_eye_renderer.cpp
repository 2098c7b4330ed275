#include "widgets/xr/xr_eye_renderer.h"

#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkMatrix4x4.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>

#include "widgets/vtk_viewport.h"

namespace tvm {

XrEyeRenderer::XrEyeRenderer(VtkViewport* viewport) : viewport_(viewport) {
  camera_->UseExplicitProjectionTransformMatrixOn();
}

int64_t XrEyeRenderer::depthFormat() const {
  vtkOpenGLFramebufferObject* vtkFbo = viewport_->renderWindow()->GetRenderFramebuffer();
  if (!vtkFbo || !vtkFbo->GetFBOIndex()) return 0;
  QOpenGLExtraFunctions* gl = QOpenGLContext::currentContext()->extraFunctions();
  GLint read = 0, bits = 0, stencil = 0, type = 0;
  gl->glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read);
  gl->glBindFramebuffer(GL_READ_FRAMEBUFFER, vtkFbo->GetFBOIndex());
  gl->glGetFramebufferAttachmentParameteriv(GL_READ_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
                                            GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &bits);
  gl->glGetFramebufferAttachmentParameteriv(GL_READ_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
                                            GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &stencil);
  gl->glGetFramebufferAttachmentParameteriv(GL_READ_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
                                            GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &type);
  gl->glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read));
  if (stencil != 0) return 0;
  if (bits == 24) return 0x81A6;                      // GL_DEPTH_COMPONENT24
  if (bits == 32 && type == GL_FLOAT) return 0x8CAC;  // GL_DEPTH_COMPONENT32F
  if (bits == 32) return 0x81A7;                      // GL_DEPTH_COMPONENT32
  return 0;
}

bool XrEyeRenderer::render(const EyeCamera& eye, int width, int height, bool copyDepth) {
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
  QOpenGLExtraFunctions* gl = QOpenGLContext::currentContext()->extraFunctions();
  GLint target = 0;
  gl->glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
  window->SetReadyForRendering(true);
  window->Render();
  window->SetReadyForRendering(false);
  bool copied = true;
  if (copyDepth) {
    while (gl->glGetError() != GL_NO_ERROR) {
    }
    gl->glBindFramebuffer(GL_READ_FRAMEBUFFER, window->GetRenderFramebuffer()->GetFBOIndex());
    gl->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(target));
    gl->glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_DEPTH_BUFFER_BIT,
                          GL_NEAREST);
    copied = gl->glGetError() == GL_NO_ERROR;
    gl->glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target));
  }
  window->SetSize(desktopWidth, desktopHeight);
  renderer->SetActiveCamera(desktop);
  return copied;
}

}  // namespace tvm
