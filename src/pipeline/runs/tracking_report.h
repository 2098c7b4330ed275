#pragma once
// tracking.json, the record a tracking run leaves in its output folder: every parameter, the
// seed, the input it came from, timings by stage, figures per frame, quality metrics and
// whether the run is complete. One builder for both writers — `tvm track`'s frame-by-frame run
// (tracking_run.h) and the all-at-once tracked copy (tracked_copy.h) — so the two files have
// the same keys and a reader (resume, inspect, the loader) need not know which wrote it.
#include <filesystem>
#include <nlohmann/json.hpp>

#include "pipeline/model/sequence.h"
#include "pipeline/quality/tracking_quality.h"
#include "pipeline/track/tracker.h"
#include "pipeline/track/tracking_settings.h"

namespace tvm {

// A run of `settings` on `sequence` (read from `input`, centers written as `format`) with no
// frame tracked yet: marked incomplete.
nlohmann::json newTrackingReport(const Sequence& sequence, const TrackingSettings& settings,
                                 CentersFormat format, const std::filesystem::path& input);

// Every frame's vertex count, as the report records them (a resumed run checks its input by
// them).
nlohmann::json frameVertexCounts(const Sequence& sequence);

// Frame f is finished: its figures replace any record of f and later frames.
void setTrackedFrame(nlohmann::json& report, const TrackingResult& result, size_t f);

// The run's overall figures. `seconds` are the stage times of all the runs that worked on the
// folder (a resumed run adds its own to the interrupted one's), `wallSeconds` likewise.
void setTrackingFigures(nlohmann::json& report, const TrackingResult& result,
                        const StageSeconds& seconds, double wallSeconds);

// The quality metrics, overall and per recorded frame; marks the report complete.
void setTrackingQuality(nlohmann::json& report, const SequenceQuality& quality);

// The stage times recorded so far (zeros for a new report), and the wall time.
StageSeconds recordedStageSeconds(const nlohmann::json& report);
double recordedWallSeconds(const nlohmann::json& report);

}  // namespace tvm
