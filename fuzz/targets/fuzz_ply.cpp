// PLY, ascii and binary (formats/ply_format.h): any bytes give a mesh or a tvm::Error. The
// seeds hold both encodings and both byte orders. Heap bound 48 × the input: a binary face
// of uchar indices adds 12 bytes of triangle per index byte, reserved ahead and copied into
// the mesh; the header's element and property records.
#include <cstdint>
#include <string_view>

#include "pipeline/formats/ply_format.h"
#include "pipeline/model/error.h"
#include "support/heap_bound.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const tvm::fuzz::HeapBound bound(size, 48);
  try {
    tvm::parsePly({reinterpret_cast<const char*>(data), size}, "fuzz.ply");
  } catch (const tvm::Error&) {
  }
  return 0;
}
