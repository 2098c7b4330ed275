#pragma once
// The View menu's display and camera actions, kept out of the main window: how the mesh is
// drawn (opaque, transparent with the opacity slider's alpha, hidden; wireframe overlay;
// smooth or flat shading; the file's texture and colours or the surface colour), remembered
// in QSettings, and the standard camera views with
// DCC-style shortcuts (1 front, 3 side, 7 top; Ctrl for the opposite side), reset and frame
// all. The same actions appear in the Display toolbar.
#include <QObject>
#include <functional>

class QAction;
class QActionGroup;
class QMenu;
class QToolBar;

namespace tvm {

class MeshPresenter;
class VtkViewport;

class ViewActions : public QObject {
  Q_OBJECT

 public:
  enum class MeshMode { Opaque, Transparent, Hidden };

  // `fit(wholeSequence)` frames the current frame or every frame of the sequence.
  ViewActions(MeshPresenter& mesh, VtkViewport& viewport, std::function<void(bool)> fit,
              QObject* parent = nullptr);

  // Adds the mesh and camera actions to the View menu and the display ones to `toolBar`.
  void addToMenu(QMenu* view);
  void addToToolBar(QToolBar* toolBar);

  void setMeshMode(MeshMode mode);
  MeshMode meshMode() const { return mode_; }
  void setWireframeOverlay(bool on);
  void setFlatShading(bool on);
  // Shows a frame's texture or per-vertex colours when its file has them (else the surface
  // colour for every frame).
  void setFileLook(bool on);
  // The alpha control was moved: a see-through mesh is wanted, so the mode follows.
  void alphaEdited();

  QAction* modeAction(MeshMode mode) const;
  QAction* wireframeAction() const { return wireframe_; }
  QAction* flatShadingAction() const { return flat_; }
  QAction* fileLookAction() const { return fileLook_; }
  QAction* frontViewAction() const { return front_; }
  QAction* sideViewAction() const { return side_; }
  QAction* topViewAction() const { return top_; }
  QAction* resetCameraAction() const { return reset_; }
  QAction* frameAllAction() const { return frameAll_; }

 signals:
  void meshModeChanged(tvm::ViewActions::MeshMode mode);

 private:
  void apply();
  void store() const;

  MeshPresenter& mesh_;
  VtkViewport& viewport_;
  std::function<void(bool)> fit_;
  MeshMode mode_ = MeshMode::Transparent;
  QActionGroup* modes_;
  QAction* opaque_;
  QAction* transparent_;
  QAction* hidden_;
  QAction* wireframe_;
  QAction* flat_;
  QAction* fileLook_;
  QAction* front_ = nullptr;
  QAction* side_ = nullptr;
  QAction* top_ = nullptr;
  QAction* reset_;
  QAction* frameAll_;
  QList<QAction*> otherViews_;
};

}  // namespace tvm
