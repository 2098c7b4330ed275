// Paint-mask sidecars (<app data>/autosave/<hash>.mask.json): per-center weights and locked
// centers of a folder, read by the edit document's readMaskFile (edit/document_files.h)
// from a scratch file and validated against the tiny sequence's center count; then what
// the workstation does with a mask it accepted: a stroke with it in the brush. A damaged or
// foreign mask reads as none, so nothing may come out of the reader. Heap bound 64 × the
// input + 8 MiB, as the edit-log targets.
#include <cstdint>
#include <optional>

#include "pipeline/edit/document_files.h"
#include "pipeline/edit/edit_session.h"
#include "support/heap_bound.h"
#include "support/scratch_file.h"
#include "support/tiny_sequence.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const tvm::fuzz::HeapBound bound(size, 64, size_t{8} << 20);
  const int centers = tvm::fuzz::tinySequence().centersPerFrame();
  const std::filesystem::path file = tvm::fuzz::writeScratch("mask.json", data, size);
  const std::optional<tvm::PaintMask> mask = tvm::readMaskFile(file, "/data/sequence", centers);
  if (!mask) return 0;
  tvm::Stroke stroke;
  stroke.brush.paint = mask->weights;
  stroke.brush.locked = mask->locked;
  stroke.operation = tvm::TranslateCenter{0, {0.1f, 0, 0}};
  stroke.brush.falloff = tvm::Falloff::gaussianRadius(0.5);
  tvm::EditSession session(tvm::fuzz::tinySequence());
  const tvm::EditStep step = session.commit(stroke);  // an accepted mask is a valid brush
  session.apply(step, false);
  return 0;
}
