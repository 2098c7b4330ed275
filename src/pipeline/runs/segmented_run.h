#pragma once
// `tvm track --segments N`: a long sequence tracked as overlapping segments (each its own
// resumable run, in its own process or on its own farm node) and stitched into one tracked
// copy. The segments' runs live in `<out>.segments/segment_<k>` beside the output folder;
// each is an ordinary frame-by-frame run (tracking_run.h) of the segment's frames on the
// whole sequence's voxel size, so a segment stopped by a signal or a requeue continues where
// it stopped. Stitching (segments/segment_stitching.h) writes `<out>` with tracking.json,
// which records the plan, every seam's figures and each segment's CPU time, and then removes
// the segments' folder.
#include <filesystem>
#include <vector>

#include "pipeline/model/progress.h"
#include "pipeline/model/sequence.h"
#include "pipeline/quality/tracking_quality.h"
#include "pipeline/segments/segment_plan.h"
#include "pipeline/segments/segment_stitching.h"
#include "pipeline/track/tracking_settings.h"

namespace tvm {

std::filesystem::path segmentsFolder(const std::filesystem::path& out);
std::filesystem::path segmentFolder(const std::filesystem::path& out, size_t k);

enum class SegmentState { Missing, Interrupted, Complete };
// Throws Error naming the folder when its tracking.json is malformed.
SegmentState segmentState(const std::filesystem::path& out, size_t k);
// Frames finished in segment k's run (0 when it has none).
size_t segmentFramesDone(const std::filesystem::path& out, size_t k);

// Tracks segment k of `plan` into its folder: a new run, the interrupted one continued, or
// nothing when it is complete. `input` is the sequence's folder (the runs' tracking.json name
// it). Throws as startTrackingRun / resumeTrackingRun; Cancelled leaves the run resumable.
void trackSegment(const Sequence& sequence, const TrackingSettings& settings, CentersFormat format,
                  const std::vector<SegmentRange>& plan, size_t k, const std::filesystem::path& out,
                  const std::filesystem::path& input, const Progress& progress = {});

struct StitchedRun {
  std::filesystem::path folder;
  StitchedTracking stitched;
  SequenceQuality quality;
  std::vector<double> segmentCpuSeconds;  // each segment's process CPU time, all its runs
};

// Stitches the complete segment runs into the new folder `out` (never over `input`) and
// removes `<out>.segments`. Throws Error naming the segment whose run is missing or
// incomplete, or when `out` exists.
StitchedRun stitchSegmentRuns(const Sequence& sequence, const TrackingSettings& settings,
                              CentersFormat format, const std::vector<SegmentRange>& plan,
                              const std::filesystem::path& out, const std::filesystem::path& input,
                              const Progress& progress = {});

// The plan tracking.json's "segments" records, for a reader (tvm farm status).
nlohmann::json seamFiguresJson(const SeamFigures& figures, double voxelSize);

}  // namespace tvm
