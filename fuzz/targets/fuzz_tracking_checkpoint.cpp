// The tracking state of an interrupted run, tracking_state.bin
// (track/tracking_checkpoint_file.h): any bytes give a state or a tvm::Error; a state that
// reads is handed to the frame tracker as `--resume` does, which accepts it for its center
// count or refuses it with a tvm::Error. Heap bound 16 × the input + 1 MiB: the state's
// arrays are the file's bytes, the tracker's neighbour graph a fixed cost per center.
#include <cstdint>
#include <string>

#include "pipeline/model/error.h"
#include "pipeline/track/frame_tracker.h"
#include "pipeline/track/tracking_checkpoint_file.h"
#include "support/heap_bound.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const tvm::fuzz::HeapBound bound(size, 16, size_t{1} << 20);
  tvm::TrackingCheckpoint checkpoint;
  try {
    checkpoint = tvm::parseTrackingCheckpoint(
        std::string(reinterpret_cast<const char*>(data), size), "tracking_state.bin");
  } catch (const tvm::Error&) {
    return 0;
  }
  tvm::TrackingSettings settings;
  settings.sampling.centers = static_cast<int>(checkpoint.firstCenters.rows());
  try {
    const tvm::FrameTracker tracker(settings, checkpoint);
  } catch (const tvm::Error&) {
  }
  return 0;
}
