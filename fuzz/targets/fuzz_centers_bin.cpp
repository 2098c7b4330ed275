// Centers .bin (formats/centers_file.h): an int32 count, then count × 3 float32; any bytes
// give centers or a tvm::Error. Heap bound 2 × the input: the centers are the file's floats.
#include <cstdint>
#include <string_view>

#include "pipeline/formats/centers_file.h"
#include "pipeline/model/error.h"
#include "support/heap_bound.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const tvm::fuzz::HeapBound bound(size, 2);
  try {
    tvm::parseCentersBin({reinterpret_cast<const char*>(data), size}, "fuzz.bin");
  } catch (const tvm::Error&) {
  }
  return 0;
}
