#pragma once
// `tvm track --segments N`: the sequence tracked as N overlapping segments by worker
// processes (this same program with --segment k, one thread each by default) and stitched;
// with --segment k, one worker's share (what a farm node runs). A rerun continues the
// segments that were interrupted and skips the finished ones.
#include <filesystem>
#include <string>
#include <vector>

#include "pipeline/model/progress.h"
#include "pipeline/model/sequence.h"
#include "pipeline/track/tracking_settings.h"

namespace tvm::cli {

struct SegmentedTrack {
  size_t segments = 1;
  size_t overlap = 4;
  int segment = -1;          // one segment only (a worker); -1: all, then stitch
  int workers = 0;           // at once (0: as many as cores, at most N)
  int threadsPerWorker = 0;  // 0: cores / workers
  // The command line to start a worker from, without the options this file sets.
  std::vector<std::string> workerArguments;
};

void runSegmentedTrack(const Sequence& sequence, const TrackingSettings& settings,
                       CentersFormat format, const std::filesystem::path& input,
                       const std::filesystem::path& out, const SegmentedTrack& options,
                       const Progress& progress);

// `arguments` (a tvm command line) without --out, --segment, --workers, --threads and --quiet,
// in either form (`--out DIR`, `--out=DIR`).
std::vector<std::string> withoutWorkerOptions(const std::vector<std::string>& arguments);

}  // namespace tvm::cli
