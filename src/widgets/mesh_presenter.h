#pragma once
// Presents one frame's triangle mesh in a renderer: lit, smooth- or flat-shaded, with an
// opacity and an optional wireframe overlay (the triangle edges drawn over the surface).
// A structure with quantities (polyscope's pattern): named per-vertex scalar quantities can
// be added and one of them shown through a colour map; none shown means the file's look or
// a uniform colour. The file's look: a frame whose file has texture coordinates and a
// material whose map_Kd image loads is drawn textured (one actor per image, its triangles
// split at UV seams, seam_split.h), one with per-vertex colours in them, the rest of the
// triangles in the uniform colour. Setting a new frame replaces the geometry only; the camera
// is never touched.
#include <vtkSmartPointer.h>
#include <QColor>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "pipeline/model/geometry.h"
#include "pipeline/model/surface_attributes.h"
#include "widgets/scalar_quantity.h"
#include "widgets/texture_images.h"

class vtkActor;
class vtkPolyData;
class vtkPolyDataMapper;
class vtkRenderer;
class vtkUnsignedCharArray;

namespace tvm {

class MeshPresenter {
 public:
  explicit MeshPresenter(vtkRenderer* renderer);
  ~MeshPresenter();
  MeshPresenter(const MeshPresenter&) = delete;
  MeshPresenter& operator=(const MeshPresenter&) = delete;

  // Replaces the shown mesh. `vertices` #V × 3, `triangles` #F × 3 indices into vertices,
  // `surface` what else the frame's file has (may be null). Per-vertex quantities belong to
  // the old mesh and are dropped.
  void setMesh(const Points& vertices, const Triangles& triangles,
               std::shared_ptr<const SurfaceAttributes> surface = nullptr);
  void clear();

  // Whether a frame's texture or colours are shown when its file has them (on by default);
  // off, every frame has the uniform colour.
  void setFileLook(bool on);
  bool fileLook() const { return fileLook_; }
  // What the current frame shows.
  enum class Look { Surface, Texture, Colors, Quantity };
  Look look() const { return look_; }
  // Why the frame's texture is not shown although it names one (an image or library that
  // cannot be read); empty otherwise.
  const std::string& lookProblem() const { return lookProblem_; }
  // The actors of the textured triangles, one per image.
  int texturedPartCount() const { return static_cast<int>(parts_.size()); }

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
  struct Part {
    vtkSmartPointer<vtkPolyDataMapper> mapper;
    vtkSmartPointer<vtkActor> actor;
  };
  void applyLook();
  bool showFileLook();
  bool buildTexturedParts(vtkUnsignedCharArray* colors);
  void clearParts();
  void updateVisibility();

  vtkRenderer* renderer_;
  vtkSmartPointer<vtkPolyData> polyData_;
  vtkSmartPointer<vtkPolyDataMapper> mapper_;
  vtkSmartPointer<vtkActor> actor_;
  // A second mapper on the same data: the overlay must not show the surface's colours.
  vtkSmartPointer<vtkPolyDataMapper> wireMapper_;
  vtkSmartPointer<vtkActor> wireActor_;
  QuantitySet quantities_;
  std::shared_ptr<const SurfaceAttributes> surface_;
  TextureImages textures_;
  std::vector<Part> parts_;
  vtkSmartPointer<vtkPolyData> rest_;  // the triangles no part draws, while there are parts
  bool restEmpty_ = false;
  bool fileLook_ = true;
  Look look_ = Look::Surface;
  std::string lookProblem_;
  Shading shading_ = Shading::Smooth;
  bool wireframe_ = false;
  double opacity_ = 1.0;
  bool transparent_ = true;
  bool visible_ = true;
  int vertexCount_ = 0;
};

}  // namespace tvm
