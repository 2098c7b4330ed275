#include "widgets/metric_centers_presenter.h"

#include <vtkActor.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPointGaussianMapper.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarsToColors.h>

#include <cmath>
#include <cstring>

#include "widgets/scalar_quantity.h"
#include "widgets/sphere_splat_shader.h"

namespace tvm {

MetricCentersPresenter::MetricCentersPresenter(vtkRenderer* renderer) : renderer_(renderer) {
  polyData_ = vtkSmartPointer<vtkPolyData>::New();
  magnitudes_ = vtkSmartPointer<vtkFloatArray>::New();
  magnitudes_->SetName("metric");
  scales_ = vtkSmartPointer<vtkFloatArray>::New();
  scales_->SetName("scale");
  mapper_ = vtkSmartPointer<vtkPointGaussianMapper>::New();
  mapper_->SetInputData(polyData_);
  mapper_->SetSplatShaderCode(kSphereSplatShader);
  mapper_->SetTriangleScale(1.0f);
  mapper_->EmissiveOff();
  mapper_->SetScaleArray("scale");
  mapper_->SetScalarModeToUsePointFieldData();
  mapper_->SelectColorArray("metric");
  mapper_->ScalarVisibilityOn();
  mapper_->UseLookupTableScalarRangeOff();
  actor_ = vtkSmartPointer<vtkActor>::New();
  actor_->SetMapper(mapper_);
  vtkProperty* property = actor_->GetProperty();
  property->SetAmbient(0.25);
  property->SetDiffuse(0.75);
  setColoring(coloring_);
  renderer_->AddActor(actor_);
  updateVisibility();
}

MetricCentersPresenter::~MetricCentersPresenter() {
  renderer_->RemoveActor(actor_);
}

void MetricCentersPresenter::setCenters(const Points& centers) {
  auto coords = vtkSmartPointer<vtkFloatArray>::New();
  coords->SetNumberOfComponents(3);
  coords->SetNumberOfTuples(centers.rows());
  if (centers.size() > 0)
    std::memcpy(coords->GetPointer(0), centers.data(), sizeof(float) * centers.size());
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(coords);
  polyData_->SetPoints(points);
  count_ = static_cast<int>(centers.rows());
  applyValues();
  updateVisibility();
}

void MetricCentersPresenter::setValues(std::span<const float> values) {
  values_.assign(values.begin(), values.end());
  applyValues();
}

void MetricCentersPresenter::setColoring(const MetricColoring& coloring) {
  coloring_ = coloring;
  const double top = coloring.max > coloring.min ? coloring.max : coloring.min + 1.0;
  table_ = makeLookupTable(ColorMap::Viridis, coloring.min, top);
  mapper_->SetLookupTable(table_);
  mapper_->SetScalarRange(coloring.min, top);
  applyValues();
}

void MetricCentersPresenter::setRadius(double radius) {
  radius_ = radius > 0 ? radius : 1.0;
  mapper_->SetScaleFactor(radius_);
}

// Magnitudes and scales in place: a metric switch rewrites two arrays of K floats.
void MetricCentersPresenter::applyValues() {
  const bool fits = static_cast<int>(values_.size()) == count_;
  magnitudes_->SetNumberOfValues(count_);
  scales_->SetNumberOfValues(count_);
  outliers_ = 0;
  for (int i = 0; i < count_; ++i) {
    const float magnitude = fits ? std::abs(values_[i]) : 0.0f;
    const bool beyond = fits && magnitude > coloring_.threshold;
    outliers_ += beyond;
    magnitudes_->SetValue(i, magnitude);
    scales_->SetValue(i, beyond ? static_cast<float>(kOutlierScale) : 1.0f);
  }
  magnitudes_->Modified();
  scales_->Modified();
  vtkPointData* data = polyData_->GetPointData();
  if (!data->HasArray("metric")) data->AddArray(magnitudes_);
  if (!data->HasArray("scale")) data->AddArray(scales_);
  polyData_->Modified();
}

void MetricCentersPresenter::setVisible(bool visible) {
  visible_ = visible;
  updateVisibility();
}

void MetricCentersPresenter::updateVisibility() {
  actor_->SetVisibility(visible_ && count_ > 0);
}

vtkScalarsToColors* MetricCentersPresenter::lookupTable() const {
  return table_;
}

vtkActor* MetricCentersPresenter::actor() const {
  return actor_;
}

}  // namespace tvm
