// The reference editor's edit files (edit/reference_edit_file.h), indices.txt and
// transformations.txt, through their real entry point. The input is split: its first byte
// is the sequence's center count K, the rest up to the first NUL the indices, after it the
// transformations. Either an edit for K centers or a tvm::Error. Heap bound 64 × the input:
// a dual quaternion (32 bytes) per line of at least 16 bytes, a center and a motion per index
// line of 2 bytes.
#include <cstdint>
#include <string>

#include "pipeline/edit/reference_edit_file.h"
#include "pipeline/model/error.h"
#include "support/heap_bound.h"
#include "support/scratch_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const int centers = data[0];
  const std::string rest(reinterpret_cast<const char*>(data) + 1, size - 1);
  const size_t split = rest.find('\0');
  const auto indices = tvm::fuzz::writeScratch("indices.txt", rest.substr(0, split));
  const auto transformations = tvm::fuzz::writeScratch(
      "transformations.txt", split == std::string::npos ? std::string() : rest.substr(split + 1));
  const tvm::fuzz::HeapBound bound(size, 64);
  try {
    tvm::readReferenceEdit(indices, transformations, centers);
  } catch (const tvm::Error&) {
  }
  return 0;
}
