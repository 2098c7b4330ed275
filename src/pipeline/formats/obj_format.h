#pragma once
// Wavefront OBJ, the format the published sequences use. Read: `v` (x y z, optionally w, or
// r g b [a] colours), `vt` (1 to 3 components), `vn`, `f` with any of the i, i/t, i//n,
// i/t/n corner forms (negative indices relative to what came before; polygons
// fan-triangulated with their corners' texture and normal indices), the `g`, `o`, `s` and
// `usemtl` statements between faces, `mtllib` and the comment lines before the first
// statement; everything else (`l`, `p`, curves, later comments, a vertex's w) is ignored.
// Written back in that order: comments, mtllib, v, vt, vn, then the faces with their
// statements where they were.
#include <filesystem>
#include <string>
#include <string_view>

#include "pipeline/formats/mesh_with_attributes.h"
#include "pipeline/model/geometry.h"
#include "pipeline/model/surface_attributes.h"

namespace tvm {

// Parses OBJ text. Throws Error naming `fileName`, the line number and the line's text on a
// malformed number, a wrong field count, a vertex, texture or normal index out of range, a
// NaN/infinite coordinate, or when the mesh has no vertices or no triangles. The attributes
// are null when the text has nothing but geometry.
MeshWithAttributes parseObjWithAttributes(std::string_view text, const std::string& fileName);
Mesh parseObj(std::string_view text, const std::string& fileName);

// The attributes' source folder is the file's (absolute).
MeshWithAttributes readObjWithAttributes(const std::filesystem::path& file);
Mesh readObj(const std::filesystem::path& file);

// Writes `v` and `f` lines (and, with attributes, everything they hold) with the shortest
// decimal text of each float, so that readObj gives back exactly the same bits.
void writeObj(const std::filesystem::path& file, const Mesh& mesh);
void writeObj(const std::filesystem::path& file, const Points& vertices, const Triangles& triangles,
              const SurfaceAttributes* attributes);

// The text writeObj writes.
std::string formatObj(const Mesh& mesh);
std::string formatObj(const Points& vertices, const Triangles& triangles,
                      const SurfaceAttributes* attributes);

}  // namespace tvm
