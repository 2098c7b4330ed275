#pragma once
// One entry point for mesh files, choosing the format from the extension (.obj, .ply, .off,
// in any letter case).
#include <filesystem>

#include "pipeline/model/geometry.h"

namespace tvm {

bool isMeshFile(const std::filesystem::path& file);

// Throws Error naming the file when the extension is not a mesh format or the file is bad.
Mesh readMesh(const std::filesystem::path& file);
// PLY is written binary little-endian.
void writeMesh(const std::filesystem::path& file, const Mesh& mesh);

}  // namespace tvm
