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
#include <vtkTexture.h>
#include <vtkTypeInt32Array.h>
#include <vtkUnsignedCharArray.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cstring>

#include "widgets/seam_split.h"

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

// The file's colours as VTK shows them: rgba bytes per vertex.
vtkSmartPointer<vtkUnsignedCharArray> colorArray(const VertexColors& colors) {
  auto array = vtkSmartPointer<vtkUnsignedCharArray>::New();
  array->SetName("Colors");
  array->SetNumberOfComponents(4);
  array->SetNumberOfTuples(colors.values.rows());
  unsigned char* out = array->GetPointer(0);
  for (Eigen::Index v = 0; v < colors.values.rows(); ++v)
    for (int c = 0; c < 4; ++c)
      *out++ = colors.byte(v, c);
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
  clearParts();
  renderer_->RemoveActor(actor_);
  renderer_->RemoveActor(wireActor_);
}

void MeshPresenter::setMesh(const Points& vertices, const Triangles& triangles,
                            std::shared_ptr<const SurfaceAttributes> surface) {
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
  // Attributes that do not fit this mesh (a caller's mistake) are not shown.
  const bool fits =
      surface &&
      (surface->texCorners.rows() == 0 || surface->texCorners.rows() == triangles.rows()) &&
      (surface->colors.empty() || surface->colors.values.rows() == vertices.rows());
  surface_ = fits ? std::move(surface) : nullptr;
  quantities_.clear();
  applyLook();
  polyData_->Modified();
}

void MeshPresenter::clear() {
  polyData_->Initialize();
  polyData_->Modified();
  vertexCount_ = 0;
  surface_.reset();
  quantities_.clear();
  applyLook();
}

void MeshPresenter::setFileLook(bool on) {
  if (on == fileLook_) return;
  fileLook_ = on;
  applyLook();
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
  const bool shown = visible_ && opacity > 0.0 && vertexCount_ > 0;
  actor_->GetProperty()->SetOpacity(opacity);
  actor_->SetVisibility(shown && !restEmpty_);
  wireActor_->SetVisibility(visible_ && wireframe_ && vertexCount_ > 0);
  // The textured parts are lit and shaded as the surface, in the texture's own colours.
  for (const Part& part : parts_) {
    part.actor->GetProperty()->DeepCopy(actor_->GetProperty());
    part.actor->GetProperty()->SetColor(1.0, 1.0, 1.0);
    part.actor->SetVisibility(shown);
  }
}

void MeshPresenter::setShading(Shading shading) {
  shading_ = shading;
  vtkProperty* property = actor_->GetProperty();
  if (shading == Shading::Flat) {
    property->SetInterpolationToFlat();
  } else {
    property->SetInterpolationToPhong();
  }
  updateVisibility();
}

void MeshPresenter::setWireframeOverlay(bool on) {
  wireframe_ = on;
  updateVisibility();
}

void MeshPresenter::setColor(const QColor& color) {
  actor_->GetProperty()->SetColor(color.redF(), color.greenF(), color.blueF());
}

void MeshPresenter::setQuantity(const std::string& name, ScalarQuantity quantity) {
  if (quantities_.set(name, std::move(quantity))) applyLook();
}

void MeshPresenter::setActiveQuantity(const std::string& name) {
  quantities_.setActive(name);
  applyLook();
}

void MeshPresenter::applyLook() {
  clearParts();
  lookProblem_.clear();
  mapper_->SetInputData(polyData_);
  polyData_->GetPointData()->SetScalars(nullptr);
  mapper_->ScalarVisibilityOff();
  look_ = Look::Surface;
  if (const ScalarQuantity* quantity = quantities_.active(static_cast<size_t>(vertexCount_))) {
    polyData_->GetPointData()->SetScalars(makeScalarArray(quantities_.activeName(), *quantity));
    mapper_->SetLookupTable(makeLookupTable(quantity->colorMap, quantity->min, quantity->max));
    mapper_->SetScalarRange(quantity->min, quantity->max);
    mapper_->UseLookupTableScalarRangeOff();
    mapper_->SetColorModeToMapScalars();
    mapper_->ScalarVisibilityOn();
    look_ = Look::Quantity;
  } else if (fileLook_ && surface_ && vertexCount_ > 0) {
    showFileLook();
  }
  updateVisibility();
}

// The texture where the frame's materials have images, its colours elsewhere (or on every
// triangle when nothing is textured); false when the file has neither.
bool MeshPresenter::showFileLook() {
  const vtkSmartPointer<vtkUnsignedCharArray> colors =
      surface_->hasColors() ? colorArray(surface_->colors) : nullptr;
  const bool textured = surface_->hasTexture() && buildTexturedParts(colors);
  if (colors) {
    vtkPolyData* shown = textured ? rest_.Get() : polyData_.Get();
    shown->GetPointData()->SetScalars(colors);
    mapper_->SetColorModeToDirectScalars();
    mapper_->ScalarVisibilityOn();
  }
  look_ = textured ? Look::Texture : colors ? Look::Colors : Look::Surface;
  return look_ != Look::Surface;
}

bool MeshPresenter::buildTexturedParts(vtkUnsignedCharArray* colors) {
  const Eigen::Index triangleCount = polyData_->GetPolys()->GetNumberOfCells();
  auto* coords = vtkFloatArray::SafeDownCast(polyData_->GetPoints()->GetData());
  auto* connectivity =
      vtkTypeInt32Array::SafeDownCast(polyData_->GetPolys()->GetConnectivityArray());
  if (!coords || !connectivity) return false;
  const Eigen::Map<const Points> vertices(coords->GetPointer(0), vertexCount_, 3);
  const Eigen::Map<const Triangles> triangles(connectivity->GetPointer(0), triangleCount, 3);
  // The triangles of each image, by the materials' ranges.
  std::vector<std::pair<vtkTexture*, std::vector<int32_t>>> groups;
  std::vector<char> textured(static_cast<size_t>(triangleCount), 0);
  using Kind = FaceStatement::Kind;
  for (const TriangleRange& range : surface_->ranges(Kind::Material, int32_t(triangleCount))) {
    vtkTexture* texture = range.name.empty() ? nullptr : textures_.diffuse(*surface_, range.name);
    if (!texture) {
      if (!textures_.problem().empty()) lookProblem_ = textures_.problem();
      continue;
    }
    auto group = std::find_if(groups.begin(), groups.end(),
                              [&](const auto& g) { return g.first == texture; });
    if (group == groups.end())
      group = groups.emplace(groups.end(), texture, std::vector<int32_t>{});
    for (int32_t t = range.first; t < range.end; ++t) {
      group->second.push_back(t);
      textured[t] = 1;
    }
  }
  if (groups.empty()) return false;
  vtkDataArray* normals = polyData_->GetPointData()->GetNormals();
  for (const auto& [texture, list] : groups) {
    Part part{vtkSmartPointer<vtkPolyDataMapper>::New(), vtkSmartPointer<vtkActor>::New()};
    part.mapper->SetInputData(splitAtSeams(vertices, triangles, list, *surface_, normals, nullptr));
    part.mapper->ScalarVisibilityOff();
    part.actor->SetMapper(part.mapper);
    part.actor->SetTexture(texture);
    part.actor->PickableOff();
    renderer_->AddActor(part.actor);
    parts_.push_back(std::move(part));
  }
  // The other triangles stay with the surface's actor, on the same points.
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  vtkIdType rest = 0;
  for (Eigen::Index t = 0; t < triangleCount; ++t)
    if (!textured[t]) {
      const vtkIdType corners[3] = {triangles(t, 0), triangles(t, 1), triangles(t, 2)};
      cells->InsertNextCell(3, corners);
      ++rest;
    }
  rest_ = vtkSmartPointer<vtkPolyData>::New();
  rest_->SetPoints(polyData_->GetPoints());
  rest_->SetPolys(cells);
  rest_->GetPointData()->SetNormals(normals);
  if (colors) rest_->GetPointData()->SetScalars(colors);
  restEmpty_ = rest == 0;
  mapper_->SetInputData(rest_);
  return true;
}

void MeshPresenter::clearParts() {
  for (const Part& part : parts_)
    renderer_->RemoveActor(part.actor);
  parts_.clear();
  rest_ = nullptr;
  restEmpty_ = false;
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
