#include "widgets/brush_presenter.h"

#include <vtkActor.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

namespace tvm {

BrushPresenter::BrushPresenter(vtkRenderer* renderer) : renderer_(renderer) {
  radius_ = makeMarker(32);
  vtkProperty* region = radius_.actor->GetProperty();
  region->SetColor(0.45, 0.75, 1.0);
  region->SetOpacity(0.18);
  region->SetSpecular(0.0);
  region->BackfaceCullingOn();  // one translucent shell, not two

  hover_ = makeMarker(16);
  hover_.actor->GetProperty()->SetColor(1.0, 1.0, 1.0);
  hover_.actor->GetProperty()->SetOpacity(0.6);

  selected_ = makeMarker(16);
  selected_.actor->GetProperty()->SetColor(0.2, 1.0, 0.35);

  for (Marker* marker : {&radius_, &hover_, &selected_})
    renderer_->AddActor(marker->actor);
}

BrushPresenter::~BrushPresenter() {
  for (Marker* marker : {&radius_, &hover_, &selected_})
    renderer_->RemoveActor(marker->actor);
}

BrushPresenter::Marker BrushPresenter::makeMarker(int resolution) {
  Marker marker;
  marker.source = vtkSmartPointer<vtkSphereSource>::New();
  marker.source->SetThetaResolution(resolution);
  marker.source->SetPhiResolution(resolution / 2 + 2);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(marker.source->GetOutputPort());
  marker.actor = vtkSmartPointer<vtkActor>::New();
  marker.actor->SetMapper(mapper);
  marker.actor->PickableOff();  // never in the way of picking a center
  marker.actor->VisibilityOff();
  return marker;
}

void BrushPresenter::place(Marker& marker, const Eigen::Vector3d& center, double radius) {
  marker.source->SetCenter(center.x(), center.y(), center.z());
  marker.source->SetRadius(radius);
  marker.actor->VisibilityOn();
}

void BrushPresenter::showRadius(const Eigen::Vector3d& center, double radius) {
  if (radius <= 0.0) return hideRadius();
  place(radius_, center, radius);
}
void BrushPresenter::hideRadius() {
  radius_.actor->VisibilityOff();
}
void BrushPresenter::showHover(const Eigen::Vector3d& center, double glyphRadius) {
  place(hover_, center, 1.6 * glyphRadius);
}
void BrushPresenter::hideHover() {
  hover_.actor->VisibilityOff();
}
void BrushPresenter::showSelected(const Eigen::Vector3d& center, double glyphRadius) {
  place(selected_, center, 1.3 * glyphRadius);
}
void BrushPresenter::hideSelected() {
  selected_.actor->VisibilityOff();
}

bool BrushPresenter::radiusVisible() const {
  return radius_.actor->GetVisibility() != 0;
}
bool BrushPresenter::hoverVisible() const {
  return hover_.actor->GetVisibility() != 0;
}
bool BrushPresenter::selectedVisible() const {
  return selected_.actor->GetVisibility() != 0;
}

}  // namespace tvm
