#pragma once
// The Inspect mode's centers: one frame's K centers as shaded sprites coloured by a metric's
// magnitude through a lookup table over a fixed range (so a colour means the same in every
// frame), the centers beyond a threshold drawn larger so they stand out at any zoom. Its own
// actor beside the editing overlay's (centers_presenter.h): the editing view recolours its
// centers for the brush on every change, the Inspect view keeps the metric.
#include <vtkSmartPointer.h>

#include <span>
#include <vector>

#include "pipeline/model/geometry.h"

class vtkActor;
class vtkFloatArray;
class vtkPointGaussianMapper;
class vtkPolyData;
class vtkRenderer;
class vtkScalarsToColors;

namespace tvm {

struct MetricColoring {
  double min = 0, max = 1;  // the colour range, over |value|
  double threshold = 1;     // |value| above it: drawn larger
};

class MetricCentersPresenter {
 public:
  explicit MetricCentersPresenter(vtkRenderer* renderer);
  ~MetricCentersPresenter();
  MetricCentersPresenter(const MetricCentersPresenter&) = delete;
  MetricCentersPresenter& operator=(const MetricCentersPresenter&) = delete;

  // The shown centers (#K × 3) and their values (K, signed; coloured by magnitude).
  void setCenters(const Points& centers);
  void setValues(std::span<const float> values);
  void setColoring(const MetricColoring& coloring);
  const MetricColoring& coloring() const { return coloring_; }
  // The sprites' radius; beyond the threshold they are `kOutlierScale` times larger.
  void setRadius(double radius);
  double radius() const { return radius_; }
  static constexpr double kOutlierScale = 1.8;

  void setVisible(bool visible);
  bool isVisible() const { return visible_; }
  int centerCount() const { return count_; }
  // How many shown centers are beyond the threshold.
  int outlierCount() const { return outliers_; }

  // The table the colours come from (the colour bar shows the same).
  vtkScalarsToColors* lookupTable() const;
  vtkActor* actor() const;

 private:
  void applyValues();
  void updateVisibility();

  vtkRenderer* renderer_;
  vtkSmartPointer<vtkPolyData> polyData_;
  vtkSmartPointer<vtkPointGaussianMapper> mapper_;
  vtkSmartPointer<vtkActor> actor_;
  vtkSmartPointer<vtkScalarsToColors> table_;
  vtkSmartPointer<vtkFloatArray> magnitudes_, scales_;
  std::vector<float> values_;
  MetricColoring coloring_;
  double radius_ = 1.0;
  bool visible_ = false;
  int count_ = 0;
  int outliers_ = 0;
};

}  // namespace tvm
