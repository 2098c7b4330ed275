#pragma once
// Fitting the camera to the data: the current frame's bounds, or the union of every frame's,
// so nothing leaves the view when the sequence plays (a jump's head at its top). Without
// vertices the camera is reset as VTK does it.
namespace tvm {

class ViewerModel;
class VtkViewport;

void fitCameraTo(VtkViewport& viewport, const ViewerModel& model, bool wholeSequence);

}  // namespace tvm
