#pragma once
// Which centers of the shown frame the user can see, for the paint tool: a stroke paints
// only centers that are drawn (viewport_edit_input.h). Painting blind — with the centers
// overlay hidden, or on a center inside a body drawn opaque — would change a mask the user
// cannot see change (the overlay shows the mask only where it is drawn). The paint tool does
// not show them by itself instead: hiding the centers or an opaque mesh is the user's choice
// of view, and a tool that changes the view on its own surprises more than one that paints
// what it shows.
#include <QObject>
#include <memory>

class vtkRenderer;

namespace tvm {

class MeshPresenter;
class SurfaceSegmentIndex;
class ViewerModel;

class CenterVisibility {
 public:
  CenterVisibility(const ViewerModel& model, const MeshPresenter& mesh, vtkRenderer* renderer);
  ~CenterVisibility();
  CenterVisibility(const CenterVisibility&) = delete;
  CenterVisibility& operator=(const CenterVisibility&) = delete;

  // Center `center` of the shown frame is drawn: the overlay is shown, the center lies in
  // front of the camera, and no triangle of an opaque mesh lies between the eye and it.
  bool isDrawn(int center) const;

 private:
  const ViewerModel& model_;
  const MeshPresenter& mesh_;
  vtkRenderer* renderer_;
  // The shown frame's triangles, indexed on the first test after the frame changed (a
  // stroke tests a few centers per mouse move, all on the same frame).
  mutable std::unique_ptr<SurfaceSegmentIndex> index_;
  // Drops the index when the shown frame changes: another frame, another sequence, or
  // frames replaced in place after an edit (the model's signals; receiver lifetime = ours).
  QObject watcher_;
};

}  // namespace tvm
