#pragma once
// Which centers of the shown frame the user can see, for the paint tool: a stroke paints
// only centers that are drawn (viewport_edit_input.h). Painting blind — with the centers
// overlay hidden, or on a center inside a body drawn opaque — would change a mask the user
// cannot see change (the overlay shows the mask only where it is drawn). The paint tool does
// not show them by itself instead: hiding the centers or an opaque mesh is the user's choice
// of view, and a tool that changes the view on its own surprises more than one that paints
// what it shows.
#include <Eigen/Core>

#include "pipeline/model/geometry.h"

class vtkRenderer;

namespace tvm {

class MeshPresenter;
class ViewerModel;

// True when the segment from `from` to `to` crosses a triangle of the mesh before `to`.
bool segmentCrossesSurface(const Points& vertices, const Triangles& triangles,
                           const Eigen::Vector3d& from, const Eigen::Vector3d& to);

class CenterVisibility {
 public:
  CenterVisibility(const ViewerModel& model, const MeshPresenter& mesh, vtkRenderer* renderer);

  // Center `center` of the shown frame is drawn: the overlay is shown, the center lies in
  // front of the camera, and no triangle of an opaque mesh lies between the eye and it.
  bool isDrawn(int center) const;

 private:
  const ViewerModel& model_;
  const MeshPresenter& mesh_;
  vtkRenderer* renderer_;
};

}  // namespace tvm
