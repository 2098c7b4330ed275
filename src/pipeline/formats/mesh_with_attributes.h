#pragma once
// A mesh file's contents: the geometry every module uses and the surface attributes only a
// save and the viewer look at (surface_attributes.h).
#include <memory>

#include "pipeline/model/geometry.h"
#include "pipeline/model/surface_attributes.h"

namespace tvm {

struct MeshWithAttributes {
  Mesh mesh;
  std::shared_ptr<SurfaceAttributes> attributes;  // null: the file holds geometry only
};

}  // namespace tvm
