#pragma once
// What the brush looks like in the viewport: its radius as a translucent sphere around the
// hovered (or dragged) center, a ring-like highlight on the hovered center and a solid one
// on the selected effector. Positions are world coordinates; nothing here knows the session.
#include <vtkSmartPointer.h>
#include <Eigen/Core>

class vtkActor;
class vtkRenderer;
class vtkSphereSource;

namespace tvm {

class BrushPresenter {
 public:
  explicit BrushPresenter(vtkRenderer* renderer);
  ~BrushPresenter();
  BrushPresenter(const BrushPresenter&) = delete;
  BrushPresenter& operator=(const BrushPresenter&) = delete;

  // The brush region: a sphere of `radius` at `center`; a radius ≤ 0 hides it.
  void showRadius(const Eigen::Vector3d& center, double radius);
  void hideRadius();
  // Highlights drawn a little larger than a center glyph of `glyphRadius`.
  void showHover(const Eigen::Vector3d& center, double glyphRadius);
  void hideHover();
  void showSelected(const Eigen::Vector3d& center, double glyphRadius);
  void hideSelected();

  bool radiusVisible() const;
  bool hoverVisible() const;
  bool selectedVisible() const;

 private:
  struct Marker {
    vtkSmartPointer<vtkSphereSource> source;
    vtkSmartPointer<vtkActor> actor;
  };
  Marker makeMarker(int resolution);
  static void place(Marker& marker, const Eigen::Vector3d& center, double radius);

  vtkRenderer* renderer_;
  Marker radius_, hover_, selected_;
};

}  // namespace tvm
