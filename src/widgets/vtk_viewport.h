#pragma once
// The 3D viewport: VTK rendering inside a Qt 6 QOpenGLWidget. Debian's VTK 9.1 Qt module is
// built for Qt 5, so this is the project's own bridge (the pattern of VTK's
// QVTKOpenGLNativeWidget): a vtkGenericOpenGLRenderWindow that does not own its context
// renders into the widget's framebuffer during paintGL, and Qt input events are forwarded to
// a vtkGenericRenderWindowInteractor with a trackball camera style. A tablet pen's tip
// works as the left mouse button (so a mouse and a pen edit the same way) and its pressure
// is kept for whoever scales the brush by it.
//
// Only Qt's GL headers come in through QOpenGLWidget; this header never includes vtk_glew.h.
#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <QImage>
#include <QOpenGLWidget>
#include <QSurfaceFormat>

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkRenderer;
class vtkObject;

namespace tvm {

class CenterPickingStyle;

class VtkViewport : public QOpenGLWidget {
  Q_OBJECT

 public:
  enum class StandardView { Front, Back, Left, Right, Top, Bottom };

  explicit VtkViewport(QWidget* parent = nullptr);
  ~VtkViewport() override;

  // The format VTK needs: OpenGL 3.2 core, depth 24, stencil 8, no multisampling (llvmpipe
  // pays for every sample). Set it as the default before the QApplication exists.
  static QSurfaceFormat defaultFormat();

  vtkRenderer* renderer() const;
  vtkGenericOpenGLRenderWindow* renderWindow() const;
  vtkGenericRenderWindowInteractor* interactor() const;
  // The trackball style, whose left click editing can take (center_picking_style.h).
  CenterPickingStyle* pickingStyle() const;
  // The world axis (0 x, 1 y, 2 z) whose key is held down to constrain a drag, or −1.
  int heldAxis() const { return heldAxis_; }
  // True while a pen's tip is down; its pressure in [0, 1] then, 1 otherwise (a mouse).
  bool isPenDown() const { return penDown_; }
  double penPressure() const { return penDown_ ? pressure_ : 1.0; }

  // Schedules a repaint; VTK renders only inside paintGL, where Qt's framebuffer is bound.
  void render();
  // Fits the camera to the visible props (or to `bounds`, xmin xmax ymin ymax zmin zmax).
  void resetCamera();
  void resetCamera(const double bounds[6]);
  void setStandardView(StandardView view);

  // Renders now and returns the viewport's pixels (device pixels, top row first).
  QImage grabViewport();
  // How long VTK's part of the last paint took (its Render call), in milliseconds.
  double lastRenderMs() const { return lastRenderMs_; }

 signals:
  // After every VTK render (for frame-rate measurements and tests).
  void rendered();
  // A pen's tip went down or moved with `pressure`, just before VTK sees the press or the
  // move (so a brush scaled by it is in place for the drag); the pen went up, just after
  // VTK saw the release.
  void penPressed(double pressure);
  void penMoved(double pressure);
  void penReleased();

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;

  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void tabletEvent(QTabletEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void keyReleaseEvent(QKeyEvent* event) override;
  void focusOutEvent(QFocusEvent* event) override;
  void enterEvent(QEnterEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  // Sends a button press or release to VTK's interactor; false for buttons VTK ignores.
  bool forwardButton(QMouseEvent* event, bool press, int repeatCount);
  // Callbacks the generic render window fires to ask about the context it does not own.
  static void onMakeCurrent(vtkObject*, unsigned long, void* clientData, void*);
  static void onIsCurrent(vtkObject*, unsigned long, void* clientData, void* callData);
  static void onInteractorRender(vtkObject*, unsigned long, void* clientData, void*);

  // Mouse position in VTK's device pixels, y up.
  void setEventPosition(const QPointF& position, Qt::KeyboardModifiers modifiers);
  void cleanupGL();

  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor_;
  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<CenterPickingStyle> style_;
  int heldAxis_ = -1;
  double lastRenderMs_ = 0;
  bool penDown_ = false;
  double pressure_ = 1.0;
  bool glInitialized_ = false;
};

}  // namespace tvm
