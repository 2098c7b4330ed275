#pragma once
// Presents one frame's triangle mesh in a renderer: lit, smooth- or flat-shaded, with an
// opacity and an optional wireframe overlay (the triangle edges drawn over the surface).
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

  // The alpha of the transparent surface: 0 transparent … 1 opaque. It applies while the
  // surface is transparent; an opaque surface draws at 1 and keeps the alpha for later.
  void setOpacity(double opacity);
  double opacity() const { return opacity_; }
  void setTransparent(bool transparent);
  bool isTransparent() const { return transparent_; }
  double effectiveOpacity() const { return transparent_ ? opacity_ : 1.0; }
  void setVisible(bool visible);
  bool isVisible() const { return visible_; }
  void setColor(const QColor& color);

  // Smooth: Phong shading of per-vertex normals. Flat: one normal per triangle (the GPU
  // takes it from the screen-space derivatives), which shows the tessellation.
  enum class Shading { Smooth, Flat };
  void setShading(Shading shading);
  Shading shading() const { return shading_; }
  // The triangle edges drawn on top of the surface (also when the surface is transparent
  // or fully faded out, but not when the mesh is hidden).
  void setWireframeOverlay(bool on);
  bool wireframeOverlay() const { return wireframe_; }

  // A named per-vertex scalar (#V values); shown with `setActiveQuantity(name)`.
  void setQuantity(const std::string& name, ScalarQuantity quantity);
  void setActiveQuantity(const std::string& name);  // empty: the uniform colour
  const std::string& activeQuantity() const { return quantities_.activeName(); }

  vtkActor* actor() const;
  vtkActor* wireframeActor() const;
  vtkPolyData* polyData() const;
  int vertexCount() const { return vertexCount_; }

 private:
  void applyQuantity();
  void updateVisibility();

  vtkRenderer* renderer_;
  vtkSmartPointer<vtkPolyData> polyData_;
  vtkSmartPointer<vtkPolyDataMapper> mapper_;
  vtkSmartPointer<vtkActor> actor_;
  // A second mapper on the same data: the overlay must not show the surface's colours.
  vtkSmartPointer<vtkPolyDataMapper> wireMapper_;
  vtkSmartPointer<vtkActor> wireActor_;
  QuantitySet quantities_;
  Shading shading_ = Shading::Smooth;
  bool wireframe_ = false;
  double opacity_ = 1.0;
  bool transparent_ = true;
  bool visible_ = true;
  int vertexCount_ = 0;
};

}  // namespace tvm
