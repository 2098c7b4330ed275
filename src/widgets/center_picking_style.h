#pragma once
// The trackball camera style, with a left click that can be taken for editing. VTK's
// trackball style swallows button-release observers, so picking on click needs a subclass:
// a left press (no modifier) first asks `press`; when it takes the click, moves go to `drag`
// and the release to `release` instead of orbiting. Plain moves (no button) go to `hover`.
// Positions are VTK display pixels (y up).
#include <vtkInteractorStyleTrackballCamera.h>

#include <functional>

namespace tvm {

class CenterPickingStyle : public vtkInteractorStyleTrackballCamera {
 public:
  static CenterPickingStyle* New();
  vtkTypeMacro(CenterPickingStyle, vtkInteractorStyleTrackballCamera)

      std::function<bool(int x, int y)> press;  // true: the click is an edit, not a camera move
  std::function<void(int x, int y)> drag;
  std::function<void(int x, int y)> release;
  std::function<void(int x, int y)> hover;

  bool isDragging() const { return dragging_; }

  void OnLeftButtonDown() override;
  void OnLeftButtonUp() override;
  void OnMouseMove() override;

 protected:
  CenterPickingStyle() = default;

 private:
  bool dragging_ = false;
};

}  // namespace tvm
