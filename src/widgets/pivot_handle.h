#pragma once
// The rotate and scale tools' pivot handle: a ring of fixed screen size around the pivot (a
// circle for rotate, a square for scale), drawn over the scene and following the pivot as
// the camera moves. Pressing inside it starts a rotate or scale drag (pivot_drag.h).
#include <vtkSmartPointer.h>
#include <Eigen/Core>

class vtkActor2D;
class vtkRegularPolygonSource;
class vtkRenderer;

namespace tvm {

class PivotHandle {
 public:
  enum class Shape { Ring, Square };

  explicit PivotHandle(vtkRenderer* renderer);
  ~PivotHandle();
  PivotHandle(const PivotHandle&) = delete;
  PivotHandle& operator=(const PivotHandle&) = delete;

  void show(const Eigen::Vector3d& pivot, Shape shape);
  void hide();
  bool isVisible() const;
  const Eigen::Vector3d& pivot() const { return pivot_; }

  // Screen radius of the ring (device pixels): presses within it (and a little beyond) grab
  // the handle.
  static constexpr double radiusPixels = 70.0;
  static constexpr double grabPixels = radiusPixels + 12.0;

 private:
  vtkRenderer* renderer_;
  vtkSmartPointer<vtkRegularPolygonSource> source_;
  vtkSmartPointer<vtkActor2D> actor_;
  Eigen::Vector3d pivot_ = Eigen::Vector3d::Zero();
};

}  // namespace tvm
