// PLY, ascii and binary (formats/ply_format.h): any bytes give a mesh or a tvm::Error. The
// seeds hold both encodings and both byte orders, with and without colours. Heap bound 48 ×
// the input: a binary face of uchar indices adds 12 bytes of triangle per index byte,
// reserved ahead and copied into the mesh; the header's element and property records; a
// uchar colour channel is a 4-byte float. Inputs up to 2 KiB are also written back in both
// encodings and read again, which must give the same mesh and attributes and the same bytes
// once more (within the fixed allowance).
#include <cstdint>
#include <string_view>

#include "pipeline/formats/ply_format.h"
#include "pipeline/model/error.h"
#include "support/heap_bound.h"
#include "support/mesh_round_trip.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const tvm::fuzz::HeapBound bound(size, 48);
  tvm::MeshWithAttributes first;
  try {
    first = tvm::parsePlyWithAttributes({reinterpret_cast<const char*>(data), size}, "fuzz.ply");
  } catch (const tvm::Error&) {
    return 0;
  }
  if (size > 2048) return 0;
  for (const auto encoding : {tvm::PlyEncoding::Ascii, tvm::PlyEncoding::BinaryLittleEndian}) {
    const tvm::SurfaceAttributes* a = first.attributes.get();
    const std::string bytes =
        tvm::formatPly(first.mesh.vertices, first.mesh.triangles, encoding, a);
    tvm::MeshWithAttributes second = tvm::parsePlyWithAttributes(bytes, "written.ply");
    // A file without comments is written with one saying who wrote it.
    if (!a || a->comments.empty()) {
      if (!second.attributes || second.attributes->comments.size() != 1) std::abort();
      second.attributes->comments.clear();
      if (!a && !second.attributes->hasColors()) second.attributes.reset();
    }
    tvm::fuzz::expectSameMesh(first, second, "PLY");
    tvm::fuzz::expectSameText(bytes,
                              tvm::formatPly(second.mesh.vertices, second.mesh.triangles, encoding,
                                             second.attributes.get()),
                              "PLY");
  }
  return 0;
}
