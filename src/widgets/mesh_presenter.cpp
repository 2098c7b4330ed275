#include "widgets/mesh_presenter.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarsToColors.h>
#include <vtkTypeInt32Array.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cstring>

namespace tvm {

namespace {

// Area-weighted vertex normals: the sum of the (unnormalized) cross products of the incident
// triangles. Cheaper than vtkPolyDataNormals (no splitting, no consistency pass), which
// matters when playback replaces the mesh every frame.
vtkSmartPointer<vtkFloatArray> vertexNormals(const Points& vertices, const Triangles& triangles) {
  Points normals = Points::Zero(vertices.rows(), 3);
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    const int a = triangles(t, 0), b = triangles(t, 1), c = triangles(t, 2);
    const Eigen::Vector3f ab = (vertices.row(b) - vertices.row(a)).transpose();
    const Eigen::Vector3f ac = (vertices.row(c) - vertices.row(a)).transpose();
    const Eigen::RowVector3f n = ab.cross(ac).transpose();
    normals.row(a) += n;
    normals.row(b) += n;
    normals.row(c) += n;
  }
  auto array = vtkSmartPointer<vtkFloatArray>::New();
  array->SetName("Normals");
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(vertices.rows());
  for (Eigen::Index v = 0; v < vertices.rows(); ++v) {
    Eigen::Vector3f n = normals.row(v);
    const float length = n.norm();
    n = length > 0.0f ? Eigen::Vector3f(n / length) : Eigen::Vector3f(0, 0, 1);
    array->SetTypedTuple(v, n.data());
  }
  return array;
}

}  // namespace

MeshPresenter::MeshPresenter(vtkRenderer* renderer) : renderer_(renderer) {
  polyData_ = vtkSmartPointer<vtkPolyData>::New();
  mapper_ = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper_->SetInputData(polyData_);
  mapper_->ScalarVisibilityOff();
  actor_ = vtkSmartPointer<vtkActor>::New();
  actor_->SetMapper(mapper_);
  vtkProperty* property = actor_->GetProperty();
  property->SetInterpolationToPhong();
  property->SetAmbient(0.12);
  property->SetDiffuse(0.8);
  property->SetSpecular(0.15);
  property->SetSpecularPower(20.0);
  setColor(QColor(205, 200, 190));
  actor_->VisibilityOff();  // nothing to show yet
  renderer_->AddActor(actor_);

  wireMapper_ = vtkSmartPointer<vtkPolyDataMapper>::New();
  wireMapper_->SetInputData(polyData_);
  wireMapper_->ScalarVisibilityOff();
  // Lines win the depth test against the polygons they lie on (VTK's default offsets).
  wireMapper_->SetResolveCoincidentTopologyToPolygonOffset();
  wireActor_ = vtkSmartPointer<vtkActor>::New();
  wireActor_->SetMapper(wireMapper_);
  vtkProperty* wire = wireActor_->GetProperty();
  wire->SetRepresentationToWireframe();
  wire->LightingOff();
  wire->SetColor(0.16, 0.17, 0.20);
  wire->SetLineWidth(1.0f);
  wireActor_->PickableOff();
  wireActor_->VisibilityOff();
  renderer_->AddActor(wireActor_);
}

MeshPresenter::~MeshPresenter() {
  renderer_->RemoveActor(actor_);
  renderer_->RemoveActor(wireActor_);
}

void MeshPresenter::setMesh(const Points& vertices, const Triangles& triangles) {
  // Copied rather than wrapped: a copy of ~10k vertices costs microseconds and leaves VTK
  // free of the lifetime of the sequence's buffers.
  auto coords = vtkSmartPointer<vtkFloatArray>::New();
  coords->SetNumberOfComponents(3);
  coords->SetNumberOfTuples(vertices.rows());
  std::memcpy(coords->GetPointer(0), vertices.data(), sizeof(float) * vertices.size());
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(coords);

  auto connectivity = vtkSmartPointer<vtkTypeInt32Array>::New();
  connectivity->SetNumberOfValues(triangles.size());
  std::memcpy(connectivity->GetPointer(0), triangles.data(), sizeof(int32_t) * triangles.size());
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(3, connectivity);

  polyData_->Initialize();
  polyData_->SetPoints(points);
  polyData_->SetPolys(cells);
  // Kept for flat shading too (VTK then ignores them), so switching back costs nothing.
  polyData_->GetPointData()->SetNormals(vertexNormals(vertices, triangles));
  vertexCount_ = static_cast<int>(vertices.rows());
  quantities_.clear();
  applyQuantity();
  polyData_->Modified();
}

void MeshPresenter::clear() {
  polyData_->Initialize();
  polyData_->Modified();
  vertexCount_ = 0;
  quantities_.clear();
  applyQuantity();
}

void MeshPresenter::setOpacity(double opacity) {
  opacity_ = std::clamp(opacity, 0.0, 1.0);
  updateVisibility();
}

void MeshPresenter::setTransparent(bool transparent) {
  transparent_ = transparent;
  updateVisibility();
}

void MeshPresenter::setVisible(bool visible) {
  visible_ = visible;
  updateVisibility();
}

void MeshPresenter::updateVisibility() {
  // A fully transparent mesh would still fill the depth buffer and hide the centers.
  const double opacity = effectiveOpacity();
  actor_->GetProperty()->SetOpacity(opacity);
  actor_->SetVisibility(visible_ && opacity > 0.0 && vertexCount_ > 0);
  wireActor_->SetVisibility(visible_ && wireframe_ && vertexCount_ > 0);
}

void MeshPresenter::setShading(Shading shading) {
  shading_ = shading;
  vtkProperty* property = actor_->GetProperty();
  if (shading == Shading::Flat) {
    property->SetInterpolationToFlat();
  } else {
    property->SetInterpolationToPhong();
  }
}

void MeshPresenter::setWireframeOverlay(bool on) {
  wireframe_ = on;
  updateVisibility();
}

void MeshPresenter::setColor(const QColor& color) {
  actor_->GetProperty()->SetColor(color.redF(), color.greenF(), color.blueF());
}

void MeshPresenter::setQuantity(const std::string& name, ScalarQuantity quantity) {
  if (quantities_.set(name, std::move(quantity))) applyQuantity();
}

void MeshPresenter::setActiveQuantity(const std::string& name) {
  quantities_.setActive(name);
  applyQuantity();
}

void MeshPresenter::applyQuantity() {
  const ScalarQuantity* quantity = quantities_.active(static_cast<size_t>(vertexCount_));
  if (!quantity) {
    polyData_->GetPointData()->SetScalars(nullptr);
    mapper_->ScalarVisibilityOff();
  } else {
    polyData_->GetPointData()->SetScalars(makeScalarArray(quantities_.activeName(), *quantity));
    mapper_->SetLookupTable(makeLookupTable(quantity->colorMap, quantity->min, quantity->max));
    mapper_->SetScalarRange(quantity->min, quantity->max);
    mapper_->UseLookupTableScalarRangeOff();
    mapper_->ScalarVisibilityOn();
  }
  updateVisibility();
}

vtkActor* MeshPresenter::actor() const {
  return actor_;
}
vtkActor* MeshPresenter::wireframeActor() const {
  return wireActor_;
}
vtkPolyData* MeshPresenter::polyData() const {
  return polyData_;
}

}  // namespace tvm
