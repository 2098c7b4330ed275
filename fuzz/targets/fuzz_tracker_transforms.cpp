// The reference tracker's transforms (formats/tracker_transforms.h): 12 numbers per center;
// any bytes give transforms or a tvm::Error, with and without the count the file name
// promises (taken from the first byte). Heap bound 24 × the input: 2 bytes per number
// ("0 ") hold 4 bytes of float, then 48 bytes of transform per 24 bytes of text.
#include <cstdint>
#include <optional>
#include <string_view>

#include "pipeline/formats/tracker_transforms.h"
#include "pipeline/model/error.h"
#include "support/heap_bound.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const tvm::fuzz::HeapBound bound(size, 24);
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (const std::optional<long long> expected :
       {std::optional<long long>(), std::optional<long long>(size ? data[0] : 0)}) {
    try {
      tvm::parseTrackerTransforms(text, "transform_4_0001.txt", expected);
    } catch (const tvm::Error&) {
    }
  }
  return 0;
}
