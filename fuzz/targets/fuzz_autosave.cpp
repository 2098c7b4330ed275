// Autosave files (the workstation's <app data>/autosave/<hash>.json): the edit log plus the
// folder it belongs to, read by the edit document's readAutosave (edit/document_files.h)
// from a scratch file, then what Recover does with a log that read: a replay on the tiny
// sequence (support/edit_replay.h). A damaged or foreign autosave reads as none, so nothing
// may come out of the reader at all. Heap bound as fuzz_edit_log: 64 × the input + 8 MiB.
#include <cstdint>
#include <optional>

#include "pipeline/edit/document_files.h"
#include "support/edit_replay.h"
#include "support/heap_bound.h"
#include "support/scratch_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const tvm::fuzz::HeapBound bound(size, 64, size_t{8} << 20);
  const std::filesystem::path file = tvm::fuzz::writeScratch("autosave.json", data, size);
  // The seeds name this folder; it need not exist for the reader.
  const std::optional<tvm::EditLog> log = tvm::readAutosave(file, "/data/sequence");
  if (log) tvm::fuzz::replayOnTinySequence(*log);
  return 0;
}
