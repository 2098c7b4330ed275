// OBJ (formats/obj_format.h): any bytes give a mesh or a tvm::Error. Heap bound 48 × the
// input: a corner of 2 bytes ("1 ") adds a triangle of 12 bytes, held in a growing scratch
// vector (up to 2×) and copied into the mesh.
#include <cstdint>
#include <string_view>

#include "pipeline/formats/obj_format.h"
#include "pipeline/model/error.h"
#include "support/heap_bound.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const tvm::fuzz::HeapBound bound(size, 48);
  try {
    tvm::parseObj({reinterpret_cast<const char*>(data), size}, "fuzz.obj");
  } catch (const tvm::Error&) {
  }
  return 0;
}
