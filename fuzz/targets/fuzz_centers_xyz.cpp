// Centers .xyz (formats/centers_file.h): one "x y z" line per center; any bytes give centers
// or a tvm::Error. Heap bound 16 × the input: a line of 6 bytes ("0 0 0\n") holds 12 bytes
// of floats, in a growing vector and then the result.
#include <cstdint>
#include <string_view>

#include "pipeline/formats/centers_file.h"
#include "pipeline/model/error.h"
#include "support/heap_bound.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const tvm::fuzz::HeapBound bound(size, 16);
  try {
    tvm::parseCentersXyz({reinterpret_cast<const char*>(data), size}, "fuzz.xyz");
  } catch (const tvm::Error&) {
  }
  return 0;
}
