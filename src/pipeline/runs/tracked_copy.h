#pragma once
// A tracked copy of a sequence, the result of `tvm track` and of the workstation's
// Sequence > Track…: the sequence's frames with the tracked centers and per-center transforms,
// saved as a new folder (never over the input) with tracking.json (every parameter, the
// seed, timings and quality metrics), so a run can be reproduced from its output.
#include <filesystem>
#include <nlohmann/json.hpp>

#include "pipeline/model/progress.h"
#include "pipeline/model/sequence.h"
#include "pipeline/quality/tracking_quality.h"
#include "pipeline/track/tracker.h"
#include "pipeline/track/tracking_settings.h"

namespace tvm {

struct TrackedCopy {
  std::filesystem::path folder;  // as written
  TrackingResult result;
  SequenceQuality quality;
  double seconds = 0;  // wall time of tracking and saving
};

// Voxelizes and tracks `sequence` (read from `input`), then saves it with its centers in
// `format` into the new folder `target` with tracking.json. Throws Error when `target`
// exists or is (inside) the input, or tracking fails; Cancelled when `progress` returns
// false (nothing is left behind: the save is atomic and tracking.json follows it).
TrackedCopy writeTrackedCopy(Sequence sequence, const TrackingSettings& settings,
                             CentersFormat format, const std::filesystem::path& target,
                             const std::filesystem::path& input, const Progress& progress = {});

// tracking.json's content for a complete run of `settings` on `sequence` (read from `input`,
// centers written as `format`), as tracking_report.h builds it for every writer.
nlohmann::json trackingReport(const Sequence& sequence, const TrackingSettings& settings,
                              CentersFormat format, const std::filesystem::path& input,
                              const TrackingResult& result, const SequenceQuality& quality,
                              double wallSeconds);

}  // namespace tvm
