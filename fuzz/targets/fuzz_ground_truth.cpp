// A generated sample's ground truth (synth/ground_truth_file.h, synth/prop_file.h),
// bones.json and prop.json, which `tvm inspect` reads from the folder it is given: the same
// bytes to both parsers, each giving its result or a tvm::Error. Heap bound 64 × the input
// + 1 MiB: JSON's tree, the standard humanoid the bones are checked against.
#include <cstdint>
#include <string>

#include "pipeline/model/error.h"
#include "pipeline/synth/ground_truth_file.h"
#include "pipeline/synth/prop_file.h"
#include "support/heap_bound.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const tvm::fuzz::HeapBound bound(size, 64, size_t{1} << 20);
  try {
    tvm::synth::parseBonesJson(text, "bones.json");
  } catch (const tvm::Error&) {
  }
  try {
    tvm::synth::parsePropJson(text, "prop.json");
  } catch (const tvm::Error&) {
  }
  return 0;
}
