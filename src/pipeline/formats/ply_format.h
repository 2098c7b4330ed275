#pragma once
// Stanford PLY: ascii, binary_little_endian and binary_big_endian. The vertex element's
// x, y, z (any scalar type) and the face element's vertex_indices (or vertex_index) list are
// read; other properties and elements are skipped; polygons are fan-triangulated.
#include <filesystem>
#include <string>
#include <string_view>

#include "pipeline/model/geometry.h"

namespace tvm {

enum class PlyEncoding { BinaryLittleEndian, Ascii };

// Throws Error naming `fileName` (and, for ascii, the line) on a malformed header or value,
// an index out of range, a non-finite coordinate, truncated data (naming the element and
// the count expected), or an empty mesh.
Mesh parsePly(std::string_view bytes, const std::string& fileName);

Mesh readPly(const std::filesystem::path& file);

// Vertices as float32, faces as a uchar-counted int32 list; the ascii text uses the
// shortest round-trip decimals, so either encoding reads back bit-exact.
std::string formatPly(const Mesh& mesh, PlyEncoding encoding = PlyEncoding::BinaryLittleEndian);
void writePly(const std::filesystem::path& file, const Mesh& mesh,
              PlyEncoding encoding = PlyEncoding::BinaryLittleEndian);

}  // namespace tvm
