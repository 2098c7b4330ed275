#pragma once
// Presents one frame's K centers as small spheres: real sphere glyphs (vtkGlyph3DMapper), or
// point sprites shaded as spheres (vtkPointGaussianMapper), which are cheaper for large K.
// Like the mesh presenter it carries named per-center scalar quantities (falloff weights,
// tracking error) shown through a colour map; none shown means a uniform colour. Center i
// is the same body part in every frame, so quantities survive a frame change.
#include <vtkSmartPointer.h>
#include <QColor>
#include <map>
#include <string>

#include "pipeline/model/geometry.h"
#include "widgets/scalar_quantity.h"

class vtkActor;
class vtkGlyph3DMapper;
class vtkPointGaussianMapper;
class vtkPointPicker;
class vtkPolyData;
class vtkRenderer;
class vtkSphereSource;

namespace tvm {

class CentersPresenter {
 public:
  enum class Style { Glyphs, Sprites };

  explicit CentersPresenter(vtkRenderer* renderer, Style style = Style::Glyphs);
  ~CentersPresenter();
  CentersPresenter(const CentersPresenter&) = delete;
  CentersPresenter& operator=(const CentersPresenter&) = delete;

  // Replaces the shown centers (#K × 3). Quantities stay when K is unchanged.
  void setCenters(const Points& centers);
  void clear();

  void setStyle(Style style);
  Style style() const { return style_; }
  void setRadius(double radius);
  double radius() const { return radius_; }
  // A radius that keeps neighbouring spheres apart: a fraction of the mean distance from a
  // center to its nearest neighbour (sampled, so it stays cheap for thousands of centers).
  static double suggestedRadius(const Points& centers);

  void setVisible(bool visible);
  bool isVisible() const { return visible_; }
  void setColor(const QColor& color);
  QColor color() const { return color_; }

  // A named per-center scalar (K values); shown with `setActiveQuantity(name)`.
  void setQuantity(const std::string& name, ScalarQuantity quantity);
  void setActiveQuantity(const std::string& name);  // empty: the uniform colour
  const std::string& activeQuantity() const { return quantities_.activeName(); }

  // The center under VTK display position (x, y) (pixels, y up), or −1. vtkPointPicker on
  // this actor only: well under a millisecond, where a hardware selector costs ~0.5 s on a
  // software rasterizer.
  int pick(int x, int y) const;

  vtkActor* actor() const;
  int centerCount() const { return count_; }

 private:
  void applyStyle();
  void applyQuantity();
  void updateVisibility();

  vtkRenderer* renderer_;
  Style style_;
  vtkSmartPointer<vtkPolyData> polyData_;
  vtkSmartPointer<vtkSphereSource> sphere_;
  vtkSmartPointer<vtkGlyph3DMapper> glyphMapper_;
  vtkSmartPointer<vtkPointGaussianMapper> spriteMapper_;
  vtkSmartPointer<vtkActor> actor_;
  vtkSmartPointer<vtkPointPicker> picker_;
  QuantitySet quantities_;
  QColor color_{255, 140, 26};
  double radius_ = 1.0;
  bool visible_ = true;
  int count_ = 0;
};

}  // namespace tvm
