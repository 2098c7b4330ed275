#pragma once
// The state an interrupted `tvm track` leaves beside its finished frames (tracking_state.bin)
// so `--resume` continues exactly: binary, little-endian, a magic and version first.
#include <filesystem>
#include <string>

#include "pipeline/track/tracker.h"

namespace tvm {

// Written into a temporary file beside `file` and renamed over it, so `file` is always a
// whole state (the old one or the new one).
void writeTrackingCheckpoint(const std::filesystem::path& file,
                             const TrackingCheckpoint& checkpoint);

// Throws Error naming the file when it is missing, not a tracking state, of another version,
// or cut short.
TrackingCheckpoint readTrackingCheckpoint(const std::filesystem::path& file);
// The same from the file's bytes (`fileName` for messages).
TrackingCheckpoint parseTrackingCheckpoint(std::string bytes, const std::string& fileName);

}  // namespace tvm
