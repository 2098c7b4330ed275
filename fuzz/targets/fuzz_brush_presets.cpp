// Brush presets, brush_presets.json in the user's config folder (widgets/brush_preset_store.h,
// the pipeline's brush JSON): the store reads the user's file beside the shipped presets, applies
// every preset it accepted to the default brush, and saves one more (writing back the entries it
// could not read, as it promises). Problems are reported, never thrown: nothing may come out
// of any of it. Heap bound 64 × the input + 2 MiB: the JSON tree and strings, the problem
// messages, the file written back.
#include <QString>
#include <cstdint>

#include "support/heap_bound.h"
#include "support/scratch_file.h"
#include "widgets/brush_preset_store.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto builtIn = tvm::fuzz::scratchFolder() / "none.json";  // no shipped presets
  const auto user = tvm::fuzz::writeScratch("config/brush_presets.json", data, size);
  const tvm::fuzz::HeapBound bound(size, 64, size_t{2} << 20);
  tvm::BrushPresetStore store(QString::fromStdString(builtIn.string()),
                              QString::fromStdString(user.string()));
  store.load();
  for (const tvm::BrushPreset& preset : store.presets())
    store.apply(preset, tvm::BrushSettings{});
  QString error;
  store.save(QStringLiteral("fuzzed"), tvm::BrushSettings{}, &error);
  return 0;
}
