// Autosave files (the workstation's <app data>/autosave/<hash>.json): the edit log plus the
// folder it belongs to. The reader is still in the GUI (app/gui/edit_autosave.cpp, readAutosave,
// Qt and the EditController around it), so this target runs its Qt-free steps as written
// there — parse, check "input_folder", editLogFromJson — and then what Recover does, a
// replay on the tiny sequence (support/edit_replay.h). When the reading moves into the
// pipeline's edit document, point this target at that function. A damaged autosave is
// ignored (nullopt), so besides tvm::Error only nlohmann's exceptions, which that reader
// catches, may come out. Heap bound as fuzz_edit_log: 64 × the input + 8 MiB.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "pipeline/edit/edit_log.h"
#include "pipeline/model/error.h"
#include "support/edit_replay.h"
#include "support/heap_bound.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const tvm::fuzz::HeapBound bound(size, 64, size_t{8} << 20);
  tvm::EditLog log;
  try {
    const nlohmann::json json = nlohmann::json::parse(data, data + size);
    if (json.value("input_folder", std::string()) != "/data/sequence") return 0;
    log = tvm::editLogFromJson(json);
  } catch (const nlohmann::json::exception&) {
    return 0;
  } catch (const tvm::Error&) {
    return 0;
  }
  tvm::fuzz::replayOnTinySequence(log);
  return 0;
}
