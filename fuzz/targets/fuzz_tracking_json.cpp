// tracking.json, the record of a `tvm track` run, through every reader that opens it from a
// folder: `tvm track --resume` (track/tracking_run.h, readInterruptedRun, with the settings
// it restores), the convergence notice of `tvm track`, `tvm inspect` and the workstation
// (track/convergence_report.h), and the loader, which names an interrupted run instead of
// missing centers files (formats/sequence_loader.h). Each gives its result or a tvm::Error.
// Heap bound 64 × the input + 1 MiB: JSON's tree, and the loader's two tiny frames.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "pipeline/formats/sequence_loader.h"
#include "pipeline/model/error.h"
#include "pipeline/runs/tracking_run.h"
#include "pipeline/track/convergence_report.h"
#include "support/heap_bound.h"
#include "support/scratch_file.h"

namespace {

// A run folder with two frames and one centers file: an interrupted run, if its
// tracking.json says so.
const std::filesystem::path& runFolder() {
  static const std::filesystem::path folder = [] {
    const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    tvm::fuzz::writeScratch("run/meshes/mesh_0.obj", triangle);
    tvm::fuzz::writeScratch("run/meshes/mesh_1.obj", triangle);
    tvm::fuzz::writeScratch("run/centers/mesh_0.xyz", std::string("0.2 0.2 0\n"));
    return tvm::fuzz::scratchFolder() / "run";
  }();
  return folder;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path& folder = runFolder();
  tvm::fuzz::writeScratch("run/tracking.json", data, size);
  const tvm::fuzz::HeapBound bound(size, 64, size_t{1} << 20);
  try {
    tvm::readInterruptedRun(folder);
  } catch (const tvm::Error&) {
  }
  const nlohmann::json report = nlohmann::json::parse(data, data + size, nullptr, false);
  try {
    if (const auto convergence = tvm::convergenceReport(report)) {
      tvm::describeConvergence(*convergence);
      tvm::toJson(*convergence);
    }
  } catch (const tvm::Error&) {
  }
  try {
    tvm::loadSequence(folder);
  } catch (const tvm::Error&) {
  }
  return 0;
}
