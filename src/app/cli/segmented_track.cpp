#include "app/cli/segmented_track.h"

#include <signal.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>
#include <thread>

#include "app/farm/child_process.h"
#include "pipeline/model/error.h"
#include "pipeline/runs/segmented_run.h"

namespace tvm::cli {
namespace fs = std::filesystem;

std::vector<std::string> withoutWorkerOptions(const std::vector<std::string>& arguments) {
  static const std::vector<std::string> valued = {"--out", "--segment", "--workers", "--threads"};
  std::vector<std::string> kept;
  for (size_t i = 0; i < arguments.size(); ++i) {
    const std::string& a = arguments[i];
    if (a == "--quiet") continue;
    if (std::find(valued.begin(), valued.end(), a) != valued.end()) {
      ++i;  // and its value
      continue;
    }
    const bool joined = std::any_of(valued.begin(), valued.end(),
                                    [&](const std::string& v) { return a.rfind(v + "=", 0) == 0; });
    if (!joined) kept.push_back(a);
  }
  return kept;
}

namespace {

std::string lastLine(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

// Runs the pending segments' workers, `workers` at a time; progress from their folders.
void runWorkers(const std::vector<size_t>& pending, const std::vector<SegmentRange>& plan,
                const fs::path& out, const SegmentedTrack& o, int workers, int threads,
                const Progress& progress) {
  struct Running {
    size_t segment;
    std::unique_ptr<farm::ChildProcess> process;
  };
  std::vector<Running> running;
  size_t next = 0;
  const size_t total = plan.back().end;
  auto stopAll = [&] {
    for (Running& r : running)
      r.process->signal(SIGTERM);  // each stops cleanly, resumable
    for (Running& r : running)
      r.process->wait();
  };
  while (next < pending.size() || !running.empty()) {
    while (next < pending.size() && running.size() < static_cast<size_t>(workers)) {
      const size_t k = pending[next++];
      std::vector<std::string> args = o.workerArguments;
      args.insert(args.end(), {"--out", out.string(), "--segment", std::to_string(k), "--threads",
                               std::to_string(threads), "--quiet"});
      const fs::path log = segmentsFolder(out) / ("segment_" + std::to_string(k) + ".log");
      running.push_back({k, std::make_unique<farm::ChildProcess>(args, log)});
    }
    for (auto it = running.begin(); it != running.end();) {
      if (!it->process->finished()) {
        ++it;
        continue;
      }
      const int code = it->process->wait();
      const size_t k = it->segment;
      running.erase(it);
      if (code != 0) {
        stopAll();
        const fs::path log = segmentsFolder(out) / ("segment_" + std::to_string(k) + ".log");
        throw Error("track: segment " + std::to_string(k) + " failed (exit " +
                    std::to_string(code) + "): " + lastLine(log) + " (" + log.string() + ")");
      }
      it = running.begin();
    }
    size_t done = 0;
    for (size_t k = 0; k < plan.size(); ++k)
      done += segmentFramesDone(out, k);
    if (progress && !progress(0.9 * double(done) / double(total + plan.size()), "segments")) {
      stopAll();
      throw Cancelled();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
}

void printSeams(const fs::path& folder, const StitchedRun& run) {
  const double voxel = run.quality.voxelSize > 0 ? run.quality.voxelSize : 1.0;
  std::cout << folder.string() << ": " << run.stitched.order.size() << " segments stitched, DFU "
            << run.quality.meanDfu << ", " << run.quality.totalOutside << " centers outside\n";
  for (size_t s = 0; s < run.stitched.seams.size(); ++s) {
    const SeamFigures& f = run.stitched.seams[s];
    std::cout << "  seam " << s << " (frames " << f.overlapFirst << "–" << f.overlapEnd - 1
              << "): match RMS " << f.matchRms / voxel << " voxels; seam jump " << f.jumpMax / voxel
              << " voxels at most (plain switch " << f.switchJumpMax / voxel
              << ") against normal motion p95 " << f.normalP95 / voxel << ", max "
              << f.normalMax / voxel << "; " << f.centersAboveOwnP95
              << " centers above their own p95; window ±" << f.windowMedian << " (max "
              << f.windowMax << ") frames\n";
  }
  for (size_t k = 0; k < run.segmentCpuSeconds.size(); ++k)
    std::cout << "  segment " << k << ": " << run.segmentCpuSeconds[k] << " s CPU\n";
}

}  // namespace

void runSegmentedTrack(const Sequence& sequence, const TrackingSettings& settings,
                       CentersFormat format, const fs::path& input, const fs::path& out,
                       const SegmentedTrack& o, const Progress& progress) {
  const std::vector<SegmentRange> plan =
      planSegments(sequence.frames.size(), o.segments, o.overlap);
  if (o.segment >= 0) {
    const size_t k = static_cast<size_t>(o.segment);
    if (k >= plan.size())
      throw Error("track: --segment " + std::to_string(k) + " is not below --segments " +
                  std::to_string(plan.size()));
    trackSegment(sequence, settings, format, plan, k, out, input, progress);
    std::cout << segmentFolder(out, k).string() << ": segment " << k << " (frames " << plan[k].first
              << "–" << plan[k].end - 1 << ") tracked\n";
    return;
  }
  if (fs::exists(out)) throw Error("track: output folder '" + out.string() + "' already exists");
  std::vector<size_t> pending;
  for (size_t k = 0; k < plan.size(); ++k)
    if (segmentState(out, k) != SegmentState::Complete) pending.push_back(k);
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const int workers =
      std::clamp(o.workers > 0 ? o.workers : cores, 1, static_cast<int>(plan.size()));
  const int threads = o.threadsPerWorker > 0 ? o.threadsPerWorker : std::max(1, cores / workers);
  fs::create_directories(segmentsFolder(out));
  runWorkers(pending, plan, out, o, workers, threads, progress);
  const StitchedRun run = stitchSegmentRuns(
      sequence, settings, format, plan, out, input,
      [&](double f, std::string_view s) { return !progress || progress(0.9 + 0.1 * f, s); });
  printSeams(run.folder, run);
}

}  // namespace tvm::cli
