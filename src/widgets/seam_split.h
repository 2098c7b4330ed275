#pragma once
// Triangles of a mesh as VTK polydata with per-point texture coordinates. VTK keeps texture
// coordinates per point, OBJ per triangle corner, so a vertex on a UV seam (whose corners use
// different coordinates) becomes one point per coordinate it is used with; each point takes
// its vertex's normal and colour, so the shading shows no seam.
#include <vtkSmartPointer.h>

#include <cstdint>
#include <vector>

#include "pipeline/model/geometry.h"
#include "pipeline/model/surface_attributes.h"

class vtkDataArray;
class vtkPolyData;

namespace tvm {

// The triangles `selected` (indices into `triangles`) of a mesh with `vertices`, split at
// the seams of `attributes`' texture corners (a corner without one gets (0, 0)).
// `vertexNormals` and `vertexColors` (#V tuples each; either may be null) are spread to the
// points.
vtkSmartPointer<vtkPolyData> splitAtSeams(const Eigen::Ref<const Points>& vertices,
                                          const Eigen::Ref<const Triangles>& triangles,
                                          const std::vector<int32_t>& selected,
                                          const SurfaceAttributes& attributes,
                                          vtkDataArray* vertexNormals, vtkDataArray* vertexColors);

}  // namespace tvm
