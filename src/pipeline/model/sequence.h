#pragma once
// The data model: a sequence of frames, each its own triangle mesh, optionally with K tracked
// centers (the same K in every frame, center i meaning the same piece of the body in every
// frame). Either every frame has centers or none has; Sequence::validate() checks that.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/model/enum_names.h"
#include "pipeline/model/geometry.h"
#include "pipeline/model/surface_attributes.h"

namespace tvm {

// How the sequence was laid out on disk, so a save writes the same layout back.
enum class CentersFormat { None, Bin, Xyz };
enum class FolderLayout {
  Subfolders,  // <seq>/meshes/*.obj, <seq>/centers/*, <seq>/settings.xml (the published editor's)
  Flat         // <seq>/*.{obj,ply,off}
};

// "bin" and "xyz" (also the files' extensions); None has no name.
const EnumNames<CentersFormat>& centersFormatNames();

struct Frame {
  Points vertices;                // #V × 3
  Triangles triangles;            // #F × 3
  std::optional<Points> centers;  // #K × 3 when tracked
  // Per-center rigid motion from the previous frame, as the reference tracker writes it.
  std::optional<std::vector<RigidTransform>> centerTransforms;

  std::string meshFileName;        // file name only, e.g. "mesh_0001.obj"
  std::string centersFileName;     // file name only, empty when no centers
  std::string transformsFileName;  // empty when none

  // Texture coordinates, normals, colours, groups and materials as the mesh file had them
  // (surface_attributes.h); null when it had geometry only. Shared, never changed in place.
  std::shared_ptr<const SurfaceAttributes> surface;
};

struct Sequence {
  std::string name;  // the folder's name
  double fps = 30.0;
  std::vector<Frame> frames;

  FolderLayout layout = FolderLayout::Subfolders;
  CentersFormat centersFormat = CentersFormat::None;

  bool hasCenters() const { return !frames.empty() && frames.front().centers.has_value(); }
  // K, or 0 when the sequence has no centers.
  int centersPerFrame() const {
    return hasCenters() ? static_cast<int>(frames.front().centers->rows()) : 0;
  }
  int frameCount() const { return static_cast<int>(frames.size()); }

  // Throws Error naming the frame when frames disagree about centers (some have them, some
  // don't, or K differs), when a triangle index is out of range, or when a frame's surface
  // attributes do not fit its mesh.
  void validate() const;
};

}  // namespace tvm
