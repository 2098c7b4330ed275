#pragma once
// Stanford PLY: ascii, binary_little_endian and binary_big_endian. The vertex element's
// x, y, z (any scalar type), its red, green, blue and optional alpha (all uchar, or all float
// or double; diffuse_red … also read), the face element's vertex_indices (or vertex_index)
// list and the header's comment lines are read; other properties and elements are skipped;
// polygons are fan-triangulated.
#include <filesystem>
#include <string>
#include <string_view>

#include "pipeline/formats/mesh_with_attributes.h"
#include "pipeline/model/geometry.h"
#include "pipeline/model/surface_attributes.h"

namespace tvm {

enum class PlyEncoding { BinaryLittleEndian, Ascii };

// Throws Error naming `fileName` (and, for ascii, the line) on a malformed header or value,
// an index out of range, a non-finite coordinate, truncated data (naming the element and
// the count expected), or an empty mesh. The attributes (colours, comments) are null when
// the file has neither.
MeshWithAttributes parsePlyWithAttributes(std::string_view bytes, const std::string& fileName);
Mesh parsePly(std::string_view bytes, const std::string& fileName);

// The attributes' source folder is the file's (absolute).
MeshWithAttributes readPlyWithAttributes(const std::filesystem::path& file);
Mesh readPly(const std::filesystem::path& file);

// Vertices as float32 (with the attributes' colours as red, green, blue [alpha] in their
// own type, uchar or float), faces as a uchar-counted int32 list; the attributes' comments,
// or one saying who wrote the file. The ascii text uses the shortest round-trip decimals, so
// either encoding reads back bit-exact. Texture coordinates, normals and face statements
// have no place in this PLY and are not written.
std::string formatPly(const Mesh& mesh, PlyEncoding encoding = PlyEncoding::BinaryLittleEndian);
std::string formatPly(const Points& vertices, const Triangles& triangles, PlyEncoding encoding,
                      const SurfaceAttributes* attributes);
void writePly(const std::filesystem::path& file, const Mesh& mesh,
              PlyEncoding encoding = PlyEncoding::BinaryLittleEndian);
void writePly(const std::filesystem::path& file, const Points& vertices, const Triangles& triangles,
              PlyEncoding encoding, const SurfaceAttributes* attributes);

}  // namespace tvm
