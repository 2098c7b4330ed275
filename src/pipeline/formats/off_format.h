#pragma once
// Object File Format (OFF): an optional 'OFF' header, a "vertices faces edges" counts line,
// vertex lines "x y z", face lines "n i_1 ... i_n" (0-based, fan-triangulated); '#' starts a
// comment. Extra values on a line (colors) are ignored.
#include <filesystem>
#include <string>
#include <string_view>

#include "pipeline/model/geometry.h"

namespace tvm {

// Throws Error naming `fileName`, the line and its text on a malformed value or count, an
// index out of range, a non-finite coordinate, a file shorter than its counts, or an empty
// mesh.
Mesh parseOff(std::string_view text, const std::string& fileName);

Mesh readOff(const std::filesystem::path& file);

// Shortest round-trip decimals: readOff gives back the same bits.
std::string formatOff(const Mesh& mesh);
void writeOff(const std::filesystem::path& file, const Mesh& mesh);

}  // namespace tvm
