#pragma once
// What a mesh file holds beyond its geometry, carried from load through editing to save and
// never processed on the way (tracking, binding and editing use vertices and triangles only):
// texture coordinates and normals, each with its own indices per triangle corner (OBJ's
// v/vt/vn indices differ, and a seam or a hard edge gives one vertex several), per-vertex
// colours, the g/o/s/usemtl statements between the faces, the mtllib names and the header's
// comment lines. A frame holds them behind a pointer to const, so copies of a sequence (the
// viewer's, a save's current frames) share them; a save of moved vertices makes a new one
// with their normals recomputed (moved_normals.h).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "pipeline/model/geometry.h"

namespace tvm {

// Texture coordinates as written: #T × C with C = 1 … 3 components (u [v [w]]).
using TexCoords = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Per-vertex colours in the file's own type and scale, so a save writes them back exactly:
// UInt8 holds 0 … 255 (PLY uchar), Float32 the numbers as written (0 … 1 by convention: PLY
// float, OBJ's `v x y z r g b`).
struct VertexColors {
  enum class Type : uint8_t { UInt8, Float32 };
  Type type = Type::UInt8;
  Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> values;  // #V × 3 or 4

  bool empty() const { return values.rows() == 0; }
  bool hasAlpha() const { return values.cols() == 4; }
  // Channel `c` (0 r, 1 g, 2 b, 3 a) of vertex `v` as 0 … 255, clamped; alpha 255 if none.
  uint8_t byte(Eigen::Index v, int c) const;
};

// A statement between faces: it holds from triangle `first` on, until the next of its kind.
struct FaceStatement {
  enum class Kind : uint8_t { Group, Object, Smoothing, Material };  // g, o, s, usemtl
  Kind kind = Kind::Group;
  int32_t first = 0;  // the triangle after it (#F when it follows the last face)
  std::string value;  // the text after the keyword as written: "arm left", "1", "skin"
};

// Triangles [first, end) under one name (a material, a group).
struct TriangleRange {
  int32_t first = 0;
  int32_t end = 0;
  std::string name;
};

struct SurfaceAttributes {
  std::vector<std::string> comments;           // header comment lines, text after the marker
  std::vector<std::string> materialLibraries;  // mtllib names, relative to sourceFolder
  std::vector<FaceStatement> statements;       // in file order (`first` never decreases)
  TexCoords texCoords;                         // #T × C
  Triangles texCorners;     // #F × 3 indices into texCoords, −1 a corner without; empty: none
  Points normals;           // #N × 3
  Triangles normalCorners;  // #F × 3 indices into normals, −1 a corner without; empty: none
  VertexColors colors;      // empty: none
  // The folder the file was read from, where mtllib names resolve; empty when made in memory.
  std::filesystem::path sourceFolder;

  bool hasTexture() const { return texCorners.rows() > 0; }
  bool hasNormals() const { return normalCorners.rows() > 0; }
  bool hasColors() const { return !colors.empty(); }

  // The runs of triangles under each statement of `kind`, in order; triangles before the
  // first such statement form a run with an empty name (none when there are none).
  std::vector<TriangleRange> ranges(FaceStatement::Kind kind, int32_t triangleCount) const;

  // Throws Error starting with `where` when the attributes do not fit a mesh of
  // `vertexCount` vertices and `triangleCount` triangles (sizes, indices, statement order).
  void check(Eigen::Index vertexCount, Eigen::Index triangleCount, const std::string& where) const;
};

}  // namespace tvm
