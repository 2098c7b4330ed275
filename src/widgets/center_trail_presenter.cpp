#include "widgets/center_trail_presenter.h"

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

#include <algorithm>

#include "widgets/scalar_quantity.h"

namespace tvm {

CenterTrailPresenter::CenterTrailPresenter(vtkRenderer* renderer) : renderer_(renderer) {
  polyData_ = vtkSmartPointer<vtkPolyData>::New();
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(polyData_);
  mapper->ScalarVisibilityOn();
  mapper->SetScalarModeToUsePointData();
  actor_ = vtkSmartPointer<vtkActor>::New();
  actor_->SetMapper(mapper);
  actor_->GetProperty()->SetLineWidth(3.0f);
  actor_->GetProperty()->SetLighting(false);
  actor_->SetVisibility(false);
  renderer_->AddActor(actor_);
}

CenterTrailPresenter::~CenterTrailPresenter() {
  renderer_->RemoveActor(actor_);
}

void CenterTrailPresenter::setTrail(const Points& positions, int firstFrame,
                                    int lastColouredFrame) {
  const auto n = static_cast<vtkIdType>(positions.rows());
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto time = vtkSmartPointer<vtkFloatArray>::New();
  time->SetName("frame");
  points->SetNumberOfPoints(n);
  time->SetNumberOfValues(n);
  auto line = vtkSmartPointer<vtkCellArray>::New();
  line->InsertNextCell(n);
  for (vtkIdType i = 0; i < n; ++i) {
    points->SetPoint(i, positions(i, 0), positions(i, 1), positions(i, 2));
    time->SetValue(i, static_cast<float>(firstFrame + i));
    line->InsertCellPoint(i);
  }
  polyData_->Initialize();
  polyData_->SetPoints(points);
  polyData_->SetLines(line);
  polyData_->GetPointData()->SetScalars(time);
  polyData_->Modified();
  auto* mapper = static_cast<vtkPolyDataMapper*>(actor_->GetMapper());
  const double last = std::max(lastColouredFrame, firstFrame + 1);
  mapper->SetLookupTable(makeLookupTable(ColorMap::CoolWarm, firstFrame, last));
  mapper->SetScalarRange(firstFrame, last);
  points_ = static_cast<int>(n);
  actor_->SetVisibility(visible_ && n > 1);
}

void CenterTrailPresenter::clear() {
  polyData_->Initialize();
  polyData_->Modified();
  points_ = 0;
  actor_->SetVisibility(false);
}

void CenterTrailPresenter::setVisible(bool visible) {
  visible_ = visible;
  actor_->SetVisibility(visible_ && points_ > 1);
}

Points trailOf(const std::vector<const Points*>& centers, int center, int frame, int halfWindow,
               int* first) {
  const int frames = static_cast<int>(centers.size());
  const int from = std::clamp(frame - halfWindow, 0, std::max(0, frames - 1));
  const int to = std::clamp(frame + halfWindow, 0, std::max(0, frames - 1));
  *first = from;
  Points out(std::max(0, to - from + 1), 3);
  if (frames == 0) return Points(0, 3);
  for (int f = from; f <= to; ++f)
    out.row(f - from) = centers[f]->row(center);
  return out;
}

vtkActor* CenterTrailPresenter::actor() const {
  return actor_;
}

}  // namespace tvm
