// OBJ (formats/obj_format.h): any bytes give a mesh or a tvm::Error. Heap bound 64 × the
// input: a corner of 2 bytes ("1 ") adds a triangle of 12 bytes, and once a texture or normal
// index appeared 12 more for each (the corners before it filled in), held in growing scratch
// vectors (up to 2×) and copied into the mesh; a 2-byte statement line ("g\n") is a 40-byte
// record in a growing vector. Measured at 8 KiB: 52 × for a fan of plain corners ended by one
// "1/1/1", 31 × for "g" lines, 25 × for comment lines. Inputs up to 2 KiB are also written back and
// read again, which must give the same mesh and attributes and, written once more, the same bytes
// (within the fixed allowance).
#include <cstdint>
#include <string_view>

#include "pipeline/formats/obj_format.h"
#include "pipeline/model/error.h"
#include "support/heap_bound.h"
#include "support/mesh_round_trip.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const tvm::fuzz::HeapBound bound(size, 64);
  tvm::MeshWithAttributes first;
  try {
    first = tvm::parseObjWithAttributes({reinterpret_cast<const char*>(data), size}, "fuzz.obj");
  } catch (const tvm::Error&) {
    return 0;
  }
  if (size > 2048) return 0;
  const std::string text =
      tvm::formatObj(first.mesh.vertices, first.mesh.triangles, first.attributes.get());
  const tvm::MeshWithAttributes second = tvm::parseObjWithAttributes(text, "written.obj");
  tvm::fuzz::expectSameMesh(first, second, "OBJ");
  tvm::fuzz::expectSameText(
      text, tvm::formatObj(second.mesh.vertices, second.mesh.triangles, second.attributes.get()),
      "OBJ");
  return 0;
}
