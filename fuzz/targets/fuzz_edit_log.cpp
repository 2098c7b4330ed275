// Edit logs, edits.json (edit/edit_log.h): any bytes give a log or a tvm::Error, and a log
// that reads replays on the tiny sequence (support/edit_replay.h) with nothing but
// tvm::Error coming out: the values a log holds (centers, frames, neighbours, radii, paint,
// locks, quaternions) reach the EditSession as `tvm edit --log` hands them over. Heap bound
// 64 × the input + 8 MiB: JSON's tree is ~30 bytes per byte of text at worst (a number per
// two characters), and the session and its undo steps are a fixed cost of the tiny sequence.
#include <cstdint>
#include <string_view>

#include "pipeline/edit/edit_log.h"
#include "pipeline/model/error.h"
#include "support/edit_replay.h"
#include "support/heap_bound.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const tvm::fuzz::HeapBound bound(size, 64, size_t{8} << 20);
  tvm::EditLog log;
  try {
    log = tvm::parseEditLog({reinterpret_cast<const char*>(data), size}, "edits.json");
  } catch (const tvm::Error&) {
    return 0;
  }
  tvm::fuzz::replayOnTinySequence(log);
  return 0;
}
