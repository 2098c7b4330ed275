// review.json (quality/review_file.h): a reviewer's notes and verdict, read by readReviewFile
// from a scratch file; what reads must write back to the same review (the workstation writes
// what it read plus its changes). Heap bound 64 × the input + 8 MiB, as the JSON readers.
#include <cstdint>

#include "pipeline/quality/review_file.h"
#include "support/heap_bound.h"
#include "support/scratch_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const tvm::fuzz::HeapBound bound(size, 64, size_t{8} << 20);
  const std::filesystem::path file = tvm::fuzz::writeScratch("review.json", data, size);
  tvm::Review review;
  try {
    review = tvm::readReviewFile(file);
  } catch (const tvm::Error&) {
    return 0;
  }
  if (tvm::reviewFromJsonText(tvm::toJsonText(review), "again") != review) __builtin_trap();
  return 0;
}
