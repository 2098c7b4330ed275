#pragma once
// Does a segment cross a triangle mesh strictly between its ends? Used for lines of sight:
// the paint tool's (is a center hidden behind the surface?) and the truth carrier's (does a
// surface vertex belong to the part a center is in?).
#include <Eigen/Core>

#include "pipeline/model/geometry.h"

namespace tvm {

// True when the segment from `from` to `to` crosses the triangle (a, b, c) strictly between
// its ends; a segment ending on the triangle (a center on the surface) does not cross it.
bool segmentCrossesTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                            const Eigen::Vector3d& c, const Eigen::Vector3d& from,
                            const Eigen::Vector3d& to);

// The same for triangle `triangle` of a mesh.
bool segmentCrossesTriangle(const Points& vertices, const Triangles& triangles,
                            Eigen::Index triangle, const Eigen::Vector3d& from,
                            const Eigen::Vector3d& to);

// The brute force: segmentCrossesTriangle for every triangle of the mesh.
bool segmentCrossesSurface(const Points& vertices, const Triangles& triangles,
                           const Eigen::Vector3d& from, const Eigen::Vector3d& to);

}  // namespace tvm
