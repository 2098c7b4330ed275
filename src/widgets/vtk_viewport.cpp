#include "widgets/vtk_viewport.h"

#include "widgets/center_picking_style.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <QElapsedTimer>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QTabletEvent>
#include <QWheelEvent>

#include <cmath>

namespace tvm {

namespace {

void addCallback(vtkObject* subject, unsigned long event,
                 void (*function)(vtkObject*, unsigned long, void*, void*), void* clientData) {
  vtkNew<vtkCallbackCommand> command;
  command->SetCallback(function);
  command->SetClientData(clientData);
  subject->AddObserver(event, command);
}

}  // namespace

VtkViewport::VtkViewport(QWidget* parent) : QOpenGLWidget(parent) {
  window_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  renderer_ = vtkSmartPointer<vtkRenderer>::New();
  interactor_ = vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();
  style_ = vtkSmartPointer<CenterPickingStyle>::New();

  // Qt owns the context and the framebuffer; VTK renders into whatever Qt has bound and blits
  // its result into it at the end of each frame.
  window_->SetOwnContext(false);
  window_->SetFrameBlitModeToBlitToCurrent();
  window_->SetMultiSamples(0);
  // Outside paintGL no framebuffer of ours is bound: a stray Render() must do nothing.
  window_->SetReadyForRendering(false);
  window_->AddRenderer(renderer_);
  renderer_->SetBackground(0.11, 0.12, 0.14);

  addCallback(window_, vtkCommand::WindowMakeCurrentEvent, &VtkViewport::onMakeCurrent, this);
  addCallback(window_, vtkCommand::WindowIsCurrentEvent, &VtkViewport::onIsCurrent, this);
  // WindowFrameEvent (VTK's "swap buffers now") needs no handler: QOpenGLWidget composes its
  // framebuffer into the window itself after paintGL.

  interactor_->SetRenderWindow(window_);
  interactor_->SetInteractorStyle(style_);
  // The style asks the interactor to render after each camera move; turn that into a Qt
  // repaint so rendering always happens inside paintGL.
  interactor_->EnableRenderOff();
  addCallback(interactor_, vtkCommand::RenderEvent, &VtkViewport::onInteractorRender, this);

  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(64, 64);
}

VtkViewport::~VtkViewport() {
  cleanupGL();
  window_->RemoveAllObservers();
  interactor_->RemoveAllObservers();
}

QSurfaceFormat VtkViewport::defaultFormat() {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  format.setAlphaBufferSize(8);
  format.setRedBufferSize(8);
  format.setGreenBufferSize(8);
  format.setBlueBufferSize(8);
  format.setSamples(0);
  format.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  return format;
}

vtkRenderer* VtkViewport::renderer() const {
  return renderer_;
}
vtkGenericOpenGLRenderWindow* VtkViewport::renderWindow() const {
  return window_;
}
vtkGenericRenderWindowInteractor* VtkViewport::interactor() const {
  return interactor_;
}
CenterPickingStyle* VtkViewport::pickingStyle() const {
  return style_;
}

void VtkViewport::render() {
  update();
}

void VtkViewport::resetCamera() {
  renderer_->ResetCamera();
  renderer_->ResetCameraClippingRange();
  render();
}

void VtkViewport::resetCamera(const double bounds[6]) {
  renderer_->ResetCamera(bounds);
  renderer_->ResetCameraClippingRange();
  render();
}

void VtkViewport::setStandardView(StandardView view) {
  vtkCamera* camera = renderer_->GetActiveCamera();
  const double* focal = camera->GetFocalPoint();
  const double distance = camera->GetDistance();
  double direction[3] = {0, 0, 1};  // from the focal point towards the camera
  double up[3] = {0, 1, 0};
  switch (view) {
    case StandardView::Front:
      break;
    case StandardView::Back:
      direction[2] = -1;
      break;
    case StandardView::Left:
      direction[0] = -1, direction[2] = 0;
      break;
    case StandardView::Right:
      direction[0] = 1, direction[2] = 0;
      break;
    case StandardView::Top:
      direction[1] = 1, direction[2] = 0, up[1] = 0, up[2] = -1;
      break;
    case StandardView::Bottom:
      direction[1] = -1, direction[2] = 0, up[1] = 0, up[2] = 1;
      break;
  }
  camera->SetPosition(focal[0] + distance * direction[0], focal[1] + distance * direction[1],
                      focal[2] + distance * direction[2]);
  camera->SetViewUp(up);
  resetCamera();
}

QImage VtkViewport::grabViewport() {
  return grabFramebuffer();
}

void VtkViewport::initializeGL() {
  // A QOpenGLWidget gets a new context when it is re-parented to another top-level window;
  // VTK's resources belong to the old one and must go with it.
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &VtkViewport::cleanupGL,
          Qt::UniqueConnection);
  const qreal ratio = devicePixelRatioF();
  window_->SetSize(std::lround(width() * ratio), std::lround(height() * ratio));
  window_->SetMapped(1);
  window_->SetIsDirect(1);
  window_->SetSupportsOpenGL(1);
  window_->SetForceMaximumHardwareLineWidth(1);
  window_->SetIsCurrent(true);
  window_->OpenGLInitContext();
  interactor_->Initialize();
  glInitialized_ = true;
}

void VtkViewport::resizeGL(int w, int h) {
  const qreal ratio = devicePixelRatioF();
  const int pw = std::lround(w * ratio), ph = std::lround(h * ratio);
  window_->SetSize(pw, ph);
  interactor_->UpdateSize(pw, ph);
}

void VtkViewport::paintGL() {
  if (!glInitialized_) return;
  QElapsedTimer clock;
  clock.start();
  window_->SetReadyForRendering(true);
  window_->Render();
  window_->SetReadyForRendering(false);
  lastRenderMs_ = clock.nsecsElapsed() / 1e6;
  // VTK leaves alpha 0 where nothing was drawn, and Qt composites the widget with that alpha:
  // make the framebuffer opaque so the background shows as VTK's background colour.
  QOpenGLFunctions* gl = context()->functions();
  gl->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  gl->glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  gl->glClear(GL_COLOR_BUFFER_BIT);
  gl->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  emit rendered();
}

void VtkViewport::cleanupGL() {
  if (!glInitialized_) return;
  makeCurrent();
  window_->Finalize();
  doneCurrent();
  glInitialized_ = false;
}

void VtkViewport::onMakeCurrent(vtkObject*, unsigned long, void* clientData, void*) {
  auto* self = static_cast<VtkViewport*>(clientData);
  // Already current inside paintGL; makeCurrent() there would rebind the same framebuffer.
  if (QOpenGLContext::currentContext() != self->context()) self->makeCurrent();
}

void VtkViewport::onIsCurrent(vtkObject*, unsigned long, void* clientData, void* callData) {
  auto* self = static_cast<VtkViewport*>(clientData);
  *static_cast<bool*>(callData) =
      self->context() != nullptr && QOpenGLContext::currentContext() == self->context();
}

void VtkViewport::onInteractorRender(vtkObject*, unsigned long, void* clientData, void*) {
  static_cast<VtkViewport*>(clientData)->update();
}

void VtkViewport::setEventPosition(const QPointF& position, Qt::KeyboardModifiers modifiers) {
  const qreal ratio = devicePixelRatioF();
  interactor_->SetEventInformationFlipY(static_cast<int>(std::lround(position.x() * ratio)),
                                        static_cast<int>(std::lround(position.y() * ratio)),
                                        (modifiers & Qt::ControlModifier) ? 1 : 0,
                                        (modifiers & Qt::ShiftModifier) ? 1 : 0);
  interactor_->SetAltKey((modifiers & Qt::AltModifier) ? 1 : 0);
}

namespace {

// The VTK event for a Qt button going down or up; NoEvent for buttons VTK does not know.
unsigned long buttonEvent(Qt::MouseButton button, bool press) {
  switch (button) {
    case Qt::LeftButton:
      return press ? vtkCommand::LeftButtonPressEvent : vtkCommand::LeftButtonReleaseEvent;
    case Qt::MiddleButton:
      return press ? vtkCommand::MiddleButtonPressEvent : vtkCommand::MiddleButtonReleaseEvent;
    case Qt::RightButton:
      return press ? vtkCommand::RightButtonPressEvent : vtkCommand::RightButtonReleaseEvent;
    default:
      return vtkCommand::NoEvent;
  }
}

}  // namespace

// The trackball style maps left = orbit (shift: pan, ctrl: spin), middle = pan, right and
// wheel = zoom. A double click is a press with a repeat count of one.
bool VtkViewport::forwardButton(QMouseEvent* event, bool press, int repeatCount) {
  const unsigned long vtkEvent = buttonEvent(event->button(), press);
  if (vtkEvent == vtkCommand::NoEvent) return false;
  setEventPosition(event->position(), event->modifiers());
  if (press) interactor_->SetRepeatCount(repeatCount);
  interactor_->InvokeEvent(vtkEvent);
  event->accept();
  return true;
}

void VtkViewport::mousePressEvent(QMouseEvent* event) {
  if (!forwardButton(event, true, 0)) QOpenGLWidget::mousePressEvent(event);
}

void VtkViewport::mouseDoubleClickEvent(QMouseEvent* event) {
  if (!forwardButton(event, true, 1)) QOpenGLWidget::mouseDoubleClickEvent(event);
}

void VtkViewport::mouseReleaseEvent(QMouseEvent* event) {
  if (!forwardButton(event, false, 0)) QOpenGLWidget::mouseReleaseEvent(event);
}

void VtkViewport::mouseMoveEvent(QMouseEvent* event) {
  setEventPosition(event->position(), event->modifiers());
  interactor_->InvokeEvent(vtkCommand::MouseMoveEvent);
  event->accept();
}

void VtkViewport::wheelEvent(QWheelEvent* event) {
  setEventPosition(event->position(), event->modifiers());
  const int delta = event->angleDelta().y();
  if (delta > 0) interactor_->InvokeEvent(vtkCommand::MouseWheelForwardEvent);
  if (delta < 0) interactor_->InvokeEvent(vtkCommand::MouseWheelBackwardEvent);
  event->accept();
}

// The pen's tip is the left button; other pen buttons are left to Qt, which turns them into
// mouse events. Accepting the rest means Qt synthesizes no mouse event as well.
void VtkViewport::tabletEvent(QTabletEvent* event) {
  const QEvent::Type type = event->type();
  if ((type == QEvent::TabletPress || type == QEvent::TabletRelease) &&
      event->button() != Qt::LeftButton) {
    event->ignore();
    return;
  }
  setEventPosition(event->position(), event->modifiers());
  switch (type) {
    case QEvent::TabletPress:
      penDown_ = true;
      pressure_ = event->pressure();
      emit penPressed(pressure_);
      interactor_->SetRepeatCount(0);
      interactor_->InvokeEvent(vtkCommand::LeftButtonPressEvent);
      break;
    case QEvent::TabletMove:
      if (penDown_) {
        pressure_ = event->pressure();
        emit penMoved(pressure_);
      }
      interactor_->InvokeEvent(vtkCommand::MouseMoveEvent);
      break;
    case QEvent::TabletRelease:
      // The release still drags with the last pressure; the pen is up after it.
      interactor_->InvokeEvent(vtkCommand::LeftButtonReleaseEvent);
      penDown_ = false;
      pressure_ = 1.0;
      emit penReleased();
      break;
    default:
      event->ignore();
      return;
  }
  event->accept();
}

// VTK's own key bindings (stereo, wireframe-everything, exit, its R reset) never reach VTK:
// keys go to the window's shortcuts (R is the scale tool, Ctrl+R resets the camera), except
// X, Y and Z, which the viewport keeps while held to constrain a drag to that axis.
namespace {

int axisOfKey(int key) {
  switch (key) {
    case Qt::Key_X:
      return 0;
    case Qt::Key_Y:
      return 1;
    case Qt::Key_Z:
      return 2;
    default:
      return -1;
  }
}

}  // namespace

void VtkViewport::keyPressEvent(QKeyEvent* event) {
  if (const int axis = axisOfKey(event->key()); axis >= 0 && event->modifiers() == Qt::NoModifier) {
    heldAxis_ = axis;
    event->accept();
    return;
  }
  QOpenGLWidget::keyPressEvent(event);
}

void VtkViewport::keyReleaseEvent(QKeyEvent* event) {
  // Auto-repeat sends release/press pairs while the key stays down.
  if (!event->isAutoRepeat() && axisOfKey(event->key()) == heldAxis_ && heldAxis_ >= 0) {
    heldAxis_ = -1;
    event->accept();
    return;
  }
  QOpenGLWidget::keyReleaseEvent(event);
}

void VtkViewport::focusOutEvent(QFocusEvent* event) {
  heldAxis_ = -1;  // the release goes elsewhere
  QOpenGLWidget::focusOutEvent(event);
}

void VtkViewport::enterEvent(QEnterEvent* event) {
  interactor_->InvokeEvent(vtkCommand::EnterEvent);
  QOpenGLWidget::enterEvent(event);
}

void VtkViewport::leaveEvent(QEvent* event) {
  interactor_->InvokeEvent(vtkCommand::LeaveEvent);
  QOpenGLWidget::leaveEvent(event);
}

}  // namespace tvm
