// Paint-mask sidecars (<app data>/autosave/<hash>.mask.json): per-center weights and locked
// centers of a folder. The reader is still in the GUI (app/gui/edit_autosave.cpp, readMask),
// so this target runs its Qt-free steps as written there — parse, check "input_folder",
// read "paint" and "locked" (range-checked integers), validate them against the folder's center
// count — and then what the workstation does with a mask it accepted: a stroke with it in the brush
// on the tiny sequence. When the reading moves into the pipeline's edit document, point this target
// at that function. Heap bound 64 × the input + 8 MiB, as the edit-log targets.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pipeline/edit/edit_session.h"
#include "pipeline/formats/json_integer.h"
#include "pipeline/model/error.h"
#include "support/heap_bound.h"
#include "support/tiny_sequence.h"

namespace {

// readMask's acceptance: paint empty or one weight in [0, 1] per center; locks ascending
// center indices.
bool fits(const std::vector<float>& paint, const std::vector<int32_t>& locked, int centers) {
  if (!paint.empty() && static_cast<int>(paint.size()) != centers) return false;
  for (const float w : paint)
    if (!(w >= 0.0f && w <= 1.0f)) return false;
  for (size_t i = 0; i < locked.size(); ++i)
    if (locked[i] < 0 || locked[i] >= centers || (i > 0 && locked[i] <= locked[i - 1]))
      return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const tvm::fuzz::HeapBound bound(size, 64, size_t{8} << 20);
  const int centers = tvm::fuzz::tinySequence().centersPerFrame();
  tvm::Stroke stroke;
  try {
    const nlohmann::json json = nlohmann::json::parse(data, data + size);
    if (json.value("input_folder", std::string()) != "/data/sequence") return 0;
    stroke.brush.paint = json.at("paint").get<std::vector<float>>();
    stroke.brush.locked = tvm::jsonIntegers<int32_t>(json.at("locked"), "locked");
  } catch (const nlohmann::json::exception&) {
    return 0;
  } catch (const tvm::Error&) {
    return 0;
  }
  if (!fits(stroke.brush.paint, stroke.brush.locked, centers)) return 0;
  stroke.operation = tvm::TranslateCenter{0, {0.1f, 0, 0}};
  stroke.brush.falloff = tvm::Falloff::gaussianRadius(0.5);
  tvm::EditSession session(tvm::fuzz::tinySequence());
  session.commit(stroke);  // an accepted mask is a valid brush: no error either
  session.undo();
  return 0;
}
