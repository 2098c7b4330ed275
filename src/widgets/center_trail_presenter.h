#pragma once
// One center's trajectory over a time window as a line through its positions, coloured by
// time (blue early, red late, through a diverging map), so a reviewer sees where a center
// slides, jumps or jitters around the current frame.
#include <vtkSmartPointer.h>

#include <vector>

#include "pipeline/model/geometry.h"

class vtkActor;
class vtkPolyData;
class vtkRenderer;

namespace tvm {

class CenterTrailPresenter {
 public:
  explicit CenterTrailPresenter(vtkRenderer* renderer);
  ~CenterTrailPresenter();
  CenterTrailPresenter(const CenterTrailPresenter&) = delete;
  CenterTrailPresenter& operator=(const CenterTrailPresenter&) = delete;

  // The positions of frames first … first + positions.rows() − 1; coloured over `frames`
  // (first, last) so the colour of a frame stays when the window moves.
  void setTrail(const Points& positions, int firstFrame, int lastColouredFrame);
  void clear();
  void setVisible(bool visible);
  int pointCount() const { return points_; }
  vtkActor* actor() const;

 private:
  vtkRenderer* renderer_;
  vtkSmartPointer<vtkPolyData> polyData_;
  vtkSmartPointer<vtkActor> actor_;
  bool visible_ = true;
  int points_ = 0;
};

// Center `center`'s positions in frames [frame − halfWindow, frame + halfWindow] ∩ the
// sequence (centers[f] is frame f's K × 3); `first` is the window's first frame.
Points trailOf(const std::vector<const Points*>& centers, int center, int frame, int halfWindow,
               int* first);

}  // namespace tvm
