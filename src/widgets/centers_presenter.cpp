#include "widgets/centers_presenter.h"

#include <vtkActor.h>
#include <vtkFloatArray.h>
#include <vtkGlyph3DMapper.h>
#include <vtkPointData.h>
#include <vtkPointGaussianMapper.h>
#include <vtkPointPicker.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarsToColors.h>
#include <vtkSphereSource.h>

#include <algorithm>
#include <cstring>
#include <limits>

#include "widgets/sphere_splat_shader.h"

namespace tvm {

CentersPresenter::CentersPresenter(vtkRenderer* renderer, Style style)
    : renderer_(renderer), style_(style) {
  polyData_ = vtkSmartPointer<vtkPolyData>::New();
  sphere_ = vtkSmartPointer<vtkSphereSource>::New();
  // Coarse spheres: at a few pixels across more facets are invisible, and 1000 glyphs of
  // 10×8 facets stay cheap on a software rasterizer.
  sphere_->SetThetaResolution(10);
  sphere_->SetPhiResolution(8);
  sphere_->SetRadius(radius_);

  glyphMapper_ = vtkSmartPointer<vtkGlyph3DMapper>::New();
  glyphMapper_->SetInputData(polyData_);
  glyphMapper_->SetSourceConnection(sphere_->GetOutputPort());
  glyphMapper_->ScalingOff();
  glyphMapper_->OrientOff();

  spriteMapper_ = vtkSmartPointer<vtkPointGaussianMapper>::New();
  spriteMapper_->SetInputData(polyData_);
  spriteMapper_->SetSplatShaderCode(kSphereSplatShader);
  // The shader draws within 1 radius; the default triangle encloses 3 (a Gaussian's 3σ), so
  // 8/9 of its fragments were shaded only to be discarded.
  spriteMapper_->SetTriangleScale(1.0f);
  spriteMapper_->EmissiveOff();

  actor_ = vtkSmartPointer<vtkActor>::New();
  vtkProperty* property = actor_->GetProperty();
  property->SetAmbient(0.25);
  property->SetDiffuse(0.75);
  property->SetSpecular(0.2);
  property->SetSpecularPower(30.0);
  setColor(color_);
  applyStyle();
  applyQuantity();
  renderer_->AddActor(actor_);

  picker_ = vtkSmartPointer<vtkPointPicker>::New();
  picker_->PickFromListOn();
  picker_->AddPickList(actor_);
  // A fraction of the window diagonal: about 6 pixels in a 900-pixel-wide view.
  picker_->SetTolerance(0.005);
}

CentersPresenter::~CentersPresenter() {
  renderer_->RemoveActor(actor_);
}

void CentersPresenter::setCenters(const Points& centers) {
  auto coords = vtkSmartPointer<vtkFloatArray>::New();
  coords->SetNumberOfComponents(3);
  coords->SetNumberOfTuples(centers.rows());
  std::memcpy(coords->GetPointer(0), centers.data(), sizeof(float) * centers.size());
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(coords);
  // The glyph mapper only needs points; the gaussian mapper draws vertices it finds in the
  // points too, so no vertex cells are needed.
  vtkDataArray* scalars = polyData_->GetPointData()->GetScalars();
  vtkSmartPointer<vtkDataArray> keep = scalars;
  polyData_->Initialize();
  polyData_->SetPoints(points);
  const int newCount = static_cast<int>(centers.rows());
  if (newCount != count_) {
    quantities_.clear();
    count_ = newCount;
    applyQuantity();
  } else if (keep) {
    polyData_->GetPointData()->SetScalars(keep);
  }
  polyData_->Modified();
  updateVisibility();
}

void CentersPresenter::clear() {
  polyData_->Initialize();
  polyData_->Modified();
  count_ = 0;
  quantities_.clear();
  applyQuantity();
  updateVisibility();
}

void CentersPresenter::setStyle(Style style) {
  style_ = style;
  applyStyle();
  applyQuantity();
}

void CentersPresenter::applyStyle() {
  if (style_ == Style::Glyphs) {
    actor_->SetMapper(glyphMapper_);
  } else {
    actor_->SetMapper(spriteMapper_);
  }
  setRadius(radius_);
}

void CentersPresenter::setRadius(double radius) {
  radius_ = radius > 0.0 ? radius : 1.0;
  sphere_->SetRadius(radius_);
  spriteMapper_->SetScaleFactor(radius_);
}

double CentersPresenter::suggestedRadius(const Points& centers) {
  const Eigen::Index k = centers.rows();
  if (k < 2) {
    return 1.0;
  }
  const Eigen::Index samples = std::min<Eigen::Index>(k, 256);
  const Eigen::Index stride = k / samples;
  double sum = 0.0;
  for (Eigen::Index s = 0; s < samples; ++s) {
    const Eigen::Index i = s * stride;
    float best = std::numeric_limits<float>::max();
    for (Eigen::Index j = 0; j < k; ++j) {
      if (j != i) best = std::min(best, (centers.row(j) - centers.row(i)).squaredNorm());
    }
    sum += std::sqrt(static_cast<double>(best));
  }
  const double meanSpacing = sum / static_cast<double>(samples);
  // A quarter of the spacing: dense samplings still read as separate points, not a blob.
  return meanSpacing > 0.0 ? meanSpacing / 4.0 : 1.0;
}

void CentersPresenter::setVisible(bool visible) {
  visible_ = visible;
  updateVisibility();
}

void CentersPresenter::updateVisibility() {
  actor_->SetVisibility(visible_ && count_ > 0);
}

void CentersPresenter::setColor(const QColor& color) {
  color_ = color;
  actor_->GetProperty()->SetColor(color.redF(), color.greenF(), color.blueF());
}

void CentersPresenter::setQuantity(const std::string& name, ScalarQuantity quantity) {
  if (quantities_.set(name, std::move(quantity))) applyQuantity();
}

void CentersPresenter::setActiveQuantity(const std::string& name) {
  quantities_.setActive(name);
  applyQuantity();
}

void CentersPresenter::applyQuantity() {
  const ScalarQuantity* quantity = quantities_.active(static_cast<size_t>(count_));
  vtkMapper* mappers[] = {glyphMapper_, spriteMapper_};
  if (!quantity) {
    polyData_->GetPointData()->SetScalars(nullptr);
    for (vtkMapper* mapper : mappers)
      mapper->ScalarVisibilityOff();
    return;
  }
  polyData_->GetPointData()->SetScalars(makeScalarArray(quantities_.activeName(), *quantity));
  const auto table = makeLookupTable(quantity->colorMap, quantity->min, quantity->max);
  for (vtkMapper* mapper : mappers) {
    mapper->SetLookupTable(table);
    mapper->SetScalarRange(quantity->min, quantity->max);
    mapper->UseLookupTableScalarRangeOff();
    mapper->ScalarVisibilityOn();
  }
  polyData_->Modified();
}

int CentersPresenter::pick(int x, int y) const {
  if (count_ == 0 || !actor_->GetVisibility()) return -1;
  if (!picker_->Pick(x, y, 0.0, renderer_)) return -1;
  const vtkIdType id = picker_->GetPointId();
  return id >= 0 && id < count_ ? static_cast<int>(id) : -1;
}

vtkActor* CentersPresenter::actor() const {
  return actor_;
}

}  // namespace tvm
