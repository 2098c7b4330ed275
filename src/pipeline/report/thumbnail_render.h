#pragma once
// A frame drawn for the report without a display: the mesh as seen from the front (looking
// down −z, y up; orthographic), z-buffered and shaded by the angle to the viewer, with chosen
// centers marked as red rings on top. Ours rather than VTK's because this VTK renders only
// through X: the report is then the same with or without a display, and the marks sit
// exactly where the projection puts the centers.
#include <Eigen/Core>
#include <vector>

#include "pipeline/model/geometry.h"
#include "pipeline/report/png_image.h"

namespace tvm::qareport {

struct ThumbnailView {
  Eigen::Vector3d lo, hi;  // the box shown (e.g. the whole sequence's, so frames compare)
  int size = 320;          // pixels on the longer side
};

// The view fitting every point given.
ThumbnailView viewOf(const std::vector<const Points*>& points, int size = 320);

RgbImage renderThumbnail(const Mesh& mesh, const Points& centers, const std::vector<int>& marked,
                         const ThumbnailView& view);

}  // namespace tvm::qareport
