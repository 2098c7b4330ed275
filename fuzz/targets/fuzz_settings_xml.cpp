// settings.xml (formats/settings_xml.h): reading never fails, so any bytes give a frame rate
// (positive and finite) with or without a warning, and nothing is thrown at all. Through the
// real entry point, from a file. Heap bound 16 × the input: pugixml's copy of the text and
// its node pages.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "pipeline/formats/settings_xml.h"
#include "support/heap_bound.h"
#include "support/scratch_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto file = tvm::fuzz::writeScratch("settings.xml", data, size);
  const tvm::fuzz::HeapBound bound(size, 16);
  const tvm::SequenceSettings settings = tvm::readSettingsXml(file);
  if (!(std::isfinite(settings.fps) && settings.fps > 0)) {
    std::fprintf(stderr, "settings.xml gave fps %g (expected positive and finite)\n", settings.fps);
    std::abort();
  }
  return 0;
}
