#include "pipeline/formats/mesh_file.h"

#include <algorithm>
#include <string>

#include "pipeline/formats/obj_format.h"
#include "pipeline/formats/off_format.h"
#include "pipeline/formats/out_of_memory.h"
#include "pipeline/formats/ply_format.h"
#include "pipeline/model/error.h"

namespace tvm {

namespace {

enum class MeshFormat { Unknown, Obj, Ply, Off };

MeshFormat formatOf(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".obj") return MeshFormat::Obj;
  if (ext == ".ply") return MeshFormat::Ply;
  if (ext == ".off") return MeshFormat::Off;
  return MeshFormat::Unknown;
}

[[noreturn]] void unknown(const std::filesystem::path& file) {
  throw Error(file.string() + ": unknown mesh format '" + file.extension().string() +
              "' (expected .obj, .ply or .off)");
}

}  // namespace

bool isMeshFile(const std::filesystem::path& file) {
  return formatOf(file) != MeshFormat::Unknown;
}

MeshWithAttributes readMeshWithAttributes(const std::filesystem::path& file) {
  return guardMemory(file, [&] {
    switch (formatOf(file)) {
      case MeshFormat::Obj:
        return readObjWithAttributes(file);
      case MeshFormat::Ply:
        return readPlyWithAttributes(file);
      case MeshFormat::Off:
        return MeshWithAttributes{readOff(file), nullptr};
      case MeshFormat::Unknown:
        break;
    }
    unknown(file);
  });
}

Mesh readMesh(const std::filesystem::path& file) {
  return std::move(readMeshWithAttributes(file).mesh);
}

void writeMesh(const std::filesystem::path& file, const Points& vertices,
               const Triangles& triangles, const SurfaceAttributes* attributes) {
  switch (formatOf(file)) {
    case MeshFormat::Obj:
      return writeObj(file, vertices, triangles, attributes);
    case MeshFormat::Ply:
      return writePly(file, vertices, triangles, PlyEncoding::BinaryLittleEndian, attributes);
    case MeshFormat::Off:
      return writeOff(file, Mesh{vertices, triangles});
    case MeshFormat::Unknown:
      break;
  }
  unknown(file);
}

void writeMesh(const std::filesystem::path& file, const Mesh& mesh) {
  writeMesh(file, mesh.vertices, mesh.triangles, nullptr);
}

}  // namespace tvm
