#pragma once
// One entry point for mesh files, choosing the format from the extension (.obj, .ply, .off,
// in any letter case).
#include <filesystem>

#include "pipeline/formats/mesh_with_attributes.h"
#include "pipeline/model/geometry.h"
#include "pipeline/model/surface_attributes.h"

namespace tvm {

bool isMeshFile(const std::filesystem::path& file);

// Throws Error naming the file when the extension is not a mesh format or the file is bad.
Mesh readMesh(const std::filesystem::path& file);
// With what else the file holds (OBJ and PLY; OFF has no attributes here).
MeshWithAttributes readMeshWithAttributes(const std::filesystem::path& file);
// PLY is written binary little-endian. `attributes` (may be null) go as far as the format
// holds them (obj_format.h, ply_format.h).
void writeMesh(const std::filesystem::path& file, const Mesh& mesh);
void writeMesh(const std::filesystem::path& file, const Points& vertices,
               const Triangles& triangles, const SurfaceAttributes* attributes);

}  // namespace tvm
