#pragma once
// Small textured sequences, as production captures come: per frame a square grid in the
// z = 0 plane (moved along x frame by frame) whose OBJ has everything a faithful save must
// keep — a comment header, mtllib, usemtl, two groups, smoothing, per-vertex normals whose
// indices equal the vertices', and texture coordinates with a seam (the left half's faces
// map to the texture's lower half, the right half's to its upper half, so the vertices on the
// middle column have two) — optionally per-vertex colours, and tracked centers on a grid in
// the plane, so it opens for editing.
#include <filesystem>
#include <string>
#include <string_view>

#include "pipeline/model/sequence.h"

namespace tvm::test {

struct TexturedSequenceOptions {
  int frames = 3;
  int cells = 8;           // grid cells per side (even: the seam is the middle column)
  int centersPerSide = 3;  // centers on a centersPerSide² grid
  bool colors = false;     // r = x, g = y, b = 0.25 per vertex
  float step = 0.05f;      // translation along x from one frame to the next
};

// The name the frames' mtllib gives, its material and texture, relative to the meshes.
inline constexpr const char* kTexturedLibrary = "materials/skin.mtl";
inline constexpr const char* kTexturedMaterial = "skin";
inline constexpr const char* kTexturedImage = "materials/skin.png";

// The sequence as if loaded from a folder (attributes without a source folder).
Sequence makeTexturedSequence(const TexturedSequenceOptions& options = {});

// Writes the published layout into the new folder `folder`: meshes/*.obj, the library and
// `imageBytes` as its map_Kd image (at kTexturedLibrary, kTexturedImage), centers/*.xyz and
// settings.xml.
void writeTexturedFolder(const Sequence& sequence, const std::filesystem::path& folder,
                         std::string_view imageBytes);

}  // namespace tvm::test
