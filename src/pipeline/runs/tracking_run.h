#pragma once
// `tvm track`'s run: a tracked copy of a sequence written frame by frame into its output
// folder, so an interrupted run (Ctrl-C, a crash) keeps every finished frame and `--resume`
// continues from the last one with the same parameters, giving the same files as an
// uninterrupted run. The folder starts as the sequence's meshes (saved atomically) with
// tracking.json marked incomplete; each finished frame adds its centers and transforms files
// (each written atomically), updates tracking.json and the tracking state
// (tracking_state.bin) it resumes from. At the end tracking.json holds the metrics and says
// complete, and the state is removed.
#include <filesystem>
#include <nlohmann/json.hpp>

#include "pipeline/model/progress.h"
#include "pipeline/model/sequence.h"
#include "pipeline/quality/tracking_quality.h"
#include "pipeline/track/tracker.h"
#include "pipeline/track/tracking_settings.h"

namespace tvm {

struct TrackingRun {
  std::filesystem::path folder;
  TrackingResult result;  // a resumed run: centers of every frame, stats of the new ones
  SequenceQuality quality;
  size_t resumedAt = 0;  // frames finished before this run (0: a fresh run)
  double seconds = 0;    // wall time of this run
};

// A fresh run into the new folder `target`. Throws Error when `target` exists or is (inside)
// `input`; Cancelled when `progress` returns false (the finished frames stay in `target`; a
// run cancelled before its first frame is done removes the folder, there is nothing to
// resume).
// `firstCenters` (K × 3): frame 0's centers as given, instead of sampled (tracking.json says
// first_centers_given).
TrackingRun startTrackingRun(const Sequence& sequence, const TrackingSettings& settings,
                             CentersFormat format, const std::filesystem::path& target,
                             const std::filesystem::path& input, const Progress& progress = {},
                             const Points* firstCenters = nullptr);

// A fresh run as `tvm track` and the workstation's Sequence > Track… both make it: frame by
// frame and resumable (startTrackingRun) — or, with settings.refinement, which needs every
// frame before it can write one, tracked whole and saved at the end (writeTrackedCopy: a
// cancel leaves nothing). Throws and cancels as those do. The sequence is copied for a
// refined run; the second form moves it in instead, for a caller done with it.
TrackingRun trackIntoNewFolder(const Sequence& sequence, const TrackingSettings& settings,
                               CentersFormat format, const std::filesystem::path& target,
                               const std::filesystem::path& input, const Progress& progress = {},
                               const Points* firstCenters = nullptr);
TrackingRun trackIntoNewFolder(Sequence&& sequence, const TrackingSettings& settings,
                               CentersFormat format, const std::filesystem::path& target,
                               const std::filesystem::path& input, const Progress& progress = {},
                               const Points* firstCenters = nullptr);

// What an interrupted run left in `folder`: its tracking.json (settings, centers format,
// frames done). Throws Error naming the folder when it holds no run, a complete one, or a
// malformed tracking.json.
struct InterruptedRun {
  nlohmann::json report;
  TrackingSettings settings;
  CentersFormat format = CentersFormat::Bin;
  size_t framesDone = 0;
  size_t frameCount = 0;
};
InterruptedRun readInterruptedRun(const std::filesystem::path& folder);

// Continues the run in `folder` on `sequence` (the same input: checked by frame count and
// mesh sizes) with the run's own settings, after removing the temporaries of the writes it
// was killed in; a run stopped before its first state was written starts over, one stopped
// after its last frame's is completed from its files. Throws Error
// as readInterruptedRun, on a sequence that differs, a damaged state, or no state of a run
// whose frame-0 centers were given; Cancelled as startTrackingRun.
TrackingRun resumeTrackingRun(const Sequence& sequence, const std::filesystem::path& folder,
                              const Progress& progress = {});

}  // namespace tvm
