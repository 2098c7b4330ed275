// OFF (formats/off_format.h): any bytes give a mesh or a tvm::Error. Heap bound 32 × the
// input: counts are checked against the bytes that follow, a face corner of 2 bytes adds 12
// bytes of triangle (growing vector, then the mesh's copy).
#include <cstdint>
#include <string_view>

#include "pipeline/formats/off_format.h"
#include "pipeline/model/error.h"
#include "support/heap_bound.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const tvm::fuzz::HeapBound bound(size, 32);
  try {
    tvm::parseOff({reinterpret_cast<const char*>(data), size}, "fuzz.off");
  } catch (const tvm::Error&) {
  }
  return 0;
}
