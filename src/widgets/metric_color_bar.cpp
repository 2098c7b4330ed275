#include "widgets/metric_color_bar.h"

#include <vtkCoordinate.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkScalarsToColors.h>
#include <vtkTextProperty.h>

namespace tvm {

MetricColorBar::MetricColorBar(vtkRenderer* renderer) : renderer_(renderer) {
  bar_ = vtkSmartPointer<vtkScalarBarActor>::New();
  bar_->SetOrientationToVertical();
  bar_->SetNumberOfLabels(5);
  bar_->SetLabelFormat("%.3g");
  bar_->SetMaximumWidthInPixels(90);
  bar_->SetMaximumHeightInPixels(320);
  // The right edge, clear of the mesh in a fitted view.
  bar_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  bar_->GetPositionCoordinate()->SetValue(0.88, 0.08);
  bar_->SetWidth(0.08);
  bar_->SetHeight(0.8);
  // Fixed point sizes: scaled to the bar's width, a long metric name became unreadable.
  bar_->UnconstrainedFontSizeOn();
  bar_->GetTitleTextProperty()->SetFontSize(13);
  bar_->GetLabelTextProperty()->SetFontSize(12);
  bar_->SetVisibility(false);
  renderer_->AddActor2D(bar_);
}

MetricColorBar::~MetricColorBar() {
  renderer_->RemoveActor2D(bar_);
}

void MetricColorBar::setTable(vtkScalarsToColors* table) {
  bar_->SetLookupTable(table);
}

void MetricColorBar::setTitle(const std::string& title) {
  bar_->SetTitle(title.c_str());
}

void MetricColorBar::setVisible(bool visible) {
  bar_->SetVisibility(visible && bar_->GetLookupTable() != nullptr);
}

bool MetricColorBar::isVisible() const {
  return bar_->GetVisibility() != 0;
}

vtkScalarBarActor* MetricColorBar::actor() const {
  return bar_;
}

}  // namespace tvm
