#pragma once
// Presents one frame's triangle mesh in a renderer: lit, smooth-shaded, with an opacity.
// A structure with quantities (polyscope's pattern): named per-vertex scalar quantities can
// be added and one of them shown through a colour map; none shown means a uniform colour.
// Setting a new frame replaces the geometry only; the camera is never touched.
#include <vtkSmartPointer.h>
#include <QColor>
#include <map>
#include <string>
#include <vector>

#include "pipeline/model/geometry.h"
#include "widgets/scalar_quantity.h"

class vtkActor;
class vtkPolyData;
class vtkPolyDataMapper;
class vtkRenderer;

namespace tvm {

class MeshPresenter {
 public:
  explicit MeshPresenter(vtkRenderer* renderer);
  ~MeshPresenter();
  MeshPresenter(const MeshPresenter&) = delete;
  MeshPresenter& operator=(const MeshPresenter&) = delete;

  // Replaces the shown mesh. `vertices` #V × 3, `triangles` #F × 3 indices into vertices.
  // Per-vertex quantities belong to the old mesh and are dropped.
  void setMesh(const Points& vertices, const Triangles& triangles);
  void clear();

  void setOpacity(double opacity);  // 0 transparent … 1 opaque
  double opacity() const { return opacity_; }
  void setVisible(bool visible);
  bool isVisible() const { return visible_; }
  void setColor(const QColor& color);

  // A named per-vertex scalar (#V values); shown with `setActiveQuantity(name)`.
  void setQuantity(const std::string& name, ScalarQuantity quantity);
  void setActiveQuantity(const std::string& name);  // empty: the uniform colour
  const std::string& activeQuantity() const { return quantities_.activeName(); }

  vtkActor* actor() const;
  vtkPolyData* polyData() const;
  int vertexCount() const { return vertexCount_; }

 private:
  void applyQuantity();
  void updateVisibility();

  vtkRenderer* renderer_;
  vtkSmartPointer<vtkPolyData> polyData_;
  vtkSmartPointer<vtkPolyDataMapper> mapper_;
  vtkSmartPointer<vtkActor> actor_;
  QuantitySet quantities_;
  double opacity_ = 1.0;
  bool visible_ = true;
  int vertexCount_ = 0;
};

}  // namespace tvm
