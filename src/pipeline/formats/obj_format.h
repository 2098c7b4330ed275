#pragma once
// Wavefront OBJ, the format the published sequences use. Only geometry is read: `v` lines
// and `f` lines (any of the i, i/t, i//n, i/t/n forms, negative indices relative to the
// vertices so far, polygons fan-triangulated); every other statement is ignored.
#include <filesystem>
#include <string>
#include <string_view>

#include "pipeline/model/geometry.h"

namespace tvm {

// Parses OBJ text. Throws Error naming `fileName`, the line number and the line's text on a
// malformed number, a wrong field count, a face index out of range, a NaN/infinite
// coordinate, or when the mesh has no vertices or no triangles.
Mesh parseObj(std::string_view text, const std::string& fileName);

Mesh readObj(const std::filesystem::path& file);

// Writes `v` and `f` lines with the shortest decimal text of each float, so that readObj
// gives back exactly the same bits.
void writeObj(const std::filesystem::path& file, const Mesh& mesh);

// The text writeObj writes.
std::string formatObj(const Mesh& mesh);

}  // namespace tvm
