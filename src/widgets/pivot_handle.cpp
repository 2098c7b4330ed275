#include "widgets/pivot_handle.h"

#include <vtkActor2D.h>
#include <vtkCoordinate.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkRegularPolygonSource.h>
#include <vtkRenderer.h>

namespace tvm {

PivotHandle::PivotHandle(vtkRenderer* renderer) : renderer_(renderer) {
  source_ = vtkSmartPointer<vtkRegularPolygonSource>::New();
  source_->GeneratePolygonOff();  // an outline: the scene stays visible inside
  source_->GeneratePolylineOn();
  source_->SetCenter(0.0, 0.0, 0.0);
  source_->SetRadius(radiusPixels);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper2D>::New();
  mapper->SetInputConnection(source_->GetOutputPort());
  actor_ = vtkSmartPointer<vtkActor2D>::New();
  actor_->SetMapper(mapper);
  // The geometry is in pixels around the actor's position, which is a world point: the ring
  // keeps its screen size and follows the pivot when the camera moves.
  actor_->GetPositionCoordinate()->SetCoordinateSystemToWorld();
  actor_->GetProperty()->SetLineWidth(2.0f);
  actor_->VisibilityOff();
  renderer_->AddActor2D(actor_);
}

PivotHandle::~PivotHandle() {
  renderer_->RemoveActor2D(actor_);
}

void PivotHandle::show(const Eigen::Vector3d& pivot, Shape shape) {
  pivot_ = pivot;
  actor_->GetPositionCoordinate()->SetValue(pivot.x(), pivot.y(), pivot.z());
  if (shape == Shape::Ring) {
    source_->SetNumberOfSides(64);
    actor_->GetProperty()->SetColor(1.0, 0.62, 0.1);
  } else {
    source_->SetNumberOfSides(4);
    actor_->GetProperty()->SetColor(0.2, 0.85, 1.0);
  }
  actor_->VisibilityOn();
}

void PivotHandle::hide() {
  actor_->VisibilityOff();
}

bool PivotHandle::isVisible() const {
  return actor_->GetVisibility() != 0;
}

}  // namespace tvm
