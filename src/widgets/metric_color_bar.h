#pragma once
// The colour bar of a colouring (vtkScalarBarActor) at the viewport's right edge: the lookup
// table's colours with its range and a title naming the metric and its unit.
#include <vtkSmartPointer.h>

#include <string>

class vtkRenderer;
class vtkScalarBarActor;
class vtkScalarsToColors;

namespace tvm {

class MetricColorBar {
 public:
  explicit MetricColorBar(vtkRenderer* renderer);
  ~MetricColorBar();
  MetricColorBar(const MetricColorBar&) = delete;
  MetricColorBar& operator=(const MetricColorBar&) = delete;

  void setTable(vtkScalarsToColors* table);
  void setTitle(const std::string& title);
  void setVisible(bool visible);
  bool isVisible() const;
  vtkScalarBarActor* actor() const;

 private:
  vtkRenderer* renderer_;
  vtkSmartPointer<vtkScalarBarActor> bar_;
};

}  // namespace tvm
