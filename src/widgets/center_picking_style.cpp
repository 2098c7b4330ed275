#include "widgets/center_picking_style.h"

#include <vtkObjectFactory.h>
#include <vtkRenderWindowInteractor.h>

namespace tvm {

vtkStandardNewMacro(CenterPickingStyle);

void CenterPickingStyle::OnLeftButtonDown() {
  vtkRenderWindowInteractor* rwi = GetInteractor();
  const int* position = rwi->GetEventPosition();
  // Shift and Ctrl keep their camera meaning (pan, spin) even over a center.
  const bool plain = !rwi->GetShiftKey() && !rwi->GetControlKey() && !rwi->GetAltKey();
  if (plain && press && press(position[0], position[1])) {
    dragging_ = true;
    return;
  }
  vtkInteractorStyleTrackballCamera::OnLeftButtonDown();
}

void CenterPickingStyle::OnLeftButtonUp() {
  if (dragging_) {
    dragging_ = false;
    const int* position = GetInteractor()->GetEventPosition();
    if (release) release(position[0], position[1]);
    return;
  }
  vtkInteractorStyleTrackballCamera::OnLeftButtonUp();
}

void CenterPickingStyle::OnMouseMove() {
  const int* position = GetInteractor()->GetEventPosition();
  if (dragging_) {
    if (drag) drag(position[0], position[1]);
    return;
  }
  vtkInteractorStyleTrackballCamera::OnMouseMove();
  if (GetState() == VTKIS_NONE && hover) hover(position[0], position[1]);
}

}  // namespace tvm
