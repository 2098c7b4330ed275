// Segmented tracking (tvm track --segments) against one sequential run of the same sequence:
// each segment tracked on its own, one thread each (the CPU time a node would spend), then
// stitched; printed per sequence and segment count:
//   - each seam's jump: the longest step of any center across the seam, relaxed and at a plain
//     switch, against the normal frame-to-frame motion (95th percentile, and largest);
//   - the stitched run's metrics (DFU, centers outside, PCA compactness, irregularity, Kabsch
//     RMSD, cell-volume drift) and their ratio to the sequential run's (the baseline);
//   - each segment's CPU time, the stitch's, and the speed-up on N machines that follows:
//     sequential CPU / (longest segment's CPU + stitch CPU).
// TVM_BENCH_SEGMENTS_SEQUENCES: a comma list of shared-data names and `humanoid` (the walk,
// generated; default "gears,bcn,humanoid"); _FRAMES caps each sequence (humanoid: 600);
// _GRID (128), _CENTERS (500), _COUNTS ("2,4"), _OVERLAP (4), _VERTICES (humanoid's, 3000).
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "pipeline/formats/sequence_loader.h"
#include "pipeline/quality/tracking_quality.h"
#include "pipeline/segments/segment_stitching.h"
#include "pipeline/track/tracker.h"
#include "pipeline/track/voxelizer.h"
#include "synth/humanoid_generator.h"

namespace {

using namespace tvm;

int envInt(const char* name, int fallback) {
  const char* text = std::getenv(name);
  return text ? std::atoi(text) : fallback;
}
std::string envText(const char* name, const char* fallback) {
  const char* text = std::getenv(name);
  return text ? text : fallback;
}
std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

double cpuSeconds() {
  return double(std::clock()) / CLOCKS_PER_SEC;
}

Sequence humanoid(int frames, int vertices) {
  synth::SynthOptions o;
  o.clip = synth::Clip::Walk;
  o.frames = frames;
  o.vertices = vertices;
  const synth::SynthSample sample = synth::synthesize(o);
  Sequence s;
  s.name = "humanoid-walk";
  for (const Mesh& mesh : sample.meshes) {
    Frame f;
    f.vertices = mesh.vertices;
    f.triangles = mesh.triangles;
    s.frames.push_back(std::move(f));
  }
  return s;
}

Sequence framesOf(const Sequence& s, size_t first, size_t end) {
  Sequence part;
  part.name = s.name;
  part.frames.assign(s.frames.begin() + long(first), s.frames.begin() + long(end));
  return part;
}

Sequence withCenters(const Sequence& s, const std::vector<Points>& centers) {
  Sequence out = framesOf(s, 0, s.frames.size());
  for (size_t f = 0; f < out.frames.size(); ++f)
    out.frames[f].centers = centers[f];
  return out;
}

void printMetrics(const char* label, const SequenceQuality& q, const SequenceQuality* base) {
  const double values[] = {q.meanDfu,      double(q.totalOutside), q.pcaCompactness,
                           q.irregularity, q.kabschRmsd,           q.volumeDrift};
  std::printf(
      "  %-11s DFU %.4f  outside %4.0f  PCA %.3f%%  irregularity %.4f  Kabsch %.4g  "
      "drift %.4f",
      label, values[0], values[1], values[2], values[3], values[4], values[5]);
  if (base) {
    const double b[] = {base->meanDfu,      double(base->totalOutside), base->pcaCompactness,
                        base->irregularity, base->kabschRmsd,           base->volumeDrift};
    std::printf("\n  %-11s", "ratio");
    const char* names[] = {"DFU", "outside", "PCA", "irregularity", "Kabsch", "drift"};
    for (int i = 0; i < 6; ++i)
      std::printf(" %s %.3f ", names[i],
                  b[i] > 0 ? values[i] / b[i] : (values[i] == 0 ? 1.0 : 0.0));
  }
  std::printf("\n");
}

void benchSequence(const std::string& name, const Sequence& sequence,
                   const TrackingSettings& settings, const std::vector<int>& counts,
                   size_t overlap) {
  std::printf("\n%s: %zu frames, grid %d, %d centers\n", name.c_str(), sequence.frames.size(),
              settings.voxelizer.resolution, settings.sampling.centers);
  const SequenceVoxels voxels = voxelizeSequence(sequence, settings.voxelizer);
  double cpu = cpuSeconds();
  auto wall = std::chrono::steady_clock::now();
  const TrackingResult sequential = [&] {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    return trackSequence(sequence, settings);
  }();
  const double sequentialCpu = cpuSeconds() - cpu;
  std::printf("  sequential: %.1f s CPU (one thread), %.1f s wall\n", sequentialCpu,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count());
  const SequenceQuality base =
      measureQuality(withCenters(sequence, sequential.centers), voxels.grids);
  printMetrics("sequential", base, nullptr);
  const double voxel = voxels.voxelSize;

  for (int count : counts) {
    const std::vector<SegmentRange> plan =
        planSegments(sequence.frames.size(), size_t(count), overlap);
    TrackingSettings own = settings;
    own.voxelizer.sharedVoxelSize = FrameVoxelizer(sequence, settings.voxelizer).sharedVoxelSize();
    std::vector<SegmentTracking> segments;
    std::vector<double> segmentCpu;
    for (const SegmentRange& r : plan) {
      const Sequence part = framesOf(sequence, r.first, r.end);
      cpu = cpuSeconds();
      tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
      TrackingResult result = trackSequence(part, own);
      segmentCpu.push_back(cpuSeconds() - cpu);
      segments.push_back({r, std::move(result.centers), std::move(result.transforms)});
    }
    cpu = cpuSeconds();
    const StitchedTracking stitched = [&] {
      tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
      return stitchSegments(segments);
    }();
    const double stitchCpu = cpuSeconds() - cpu;
    std::printf(" %d segments (overlap %zu):\n", count, overlap);
    for (size_t s = 0; s < stitched.seams.size(); ++s) {
      const SeamFigures& f = stitched.seams[s];
      std::printf(
          "  seam %zu (frames %zu-%zu): match RMS %.3f vox; seam jump max %.3f p95 %.3f vox "
          "(plain switch max %.3f p95 %.3f) vs normal step p95 %.3f max %.3f; longest step in "
          "the windows %.3f; worst jump/own p95 %.2f, %d of %d centers above own p95; window "
          "±%d (max %d)\n",
          s, f.overlapFirst, f.overlapEnd - 1, f.matchRms / voxel, f.jumpMax / voxel,
          f.jumpP95 / voxel, f.switchJumpMax / voxel, f.switchJumpP95 / voxel, f.normalP95 / voxel,
          f.normalMax / voxel, f.stepMax / voxel, f.worstRatio, f.centersAboveOwnP95,
          settings.sampling.centers, f.windowMedian, f.windowMax);
    }
    const SequenceQuality q = measureQuality(withCenters(sequence, stitched.centers), voxels.grids);
    printMetrics("stitched", q, &base);
    double longest = 0, total = 0;
    std::printf("  segment CPU:");
    for (double s : segmentCpu) {
      std::printf(" %.1f", s);
      longest = std::max(longest, s);
      total += s;
    }
    std::printf(" s (sum %.1f, %.2f× the sequential run's); stitch %.2f s CPU\n", total,
                total / sequentialCpu, stitchCpu);
    std::printf("  speed-up on %d machines: %.2f× (sequential CPU / (longest segment + stitch))\n",
                count, sequentialCpu / (longest + stitchCpu));
  }
}

}  // namespace

int main() {
  TrackingSettings settings;
  settings.voxelizer.resolution = envInt("TVM_BENCH_SEGMENTS_GRID", 128);
  settings.sampling.centers = envInt("TVM_BENCH_SEGMENTS_CENTERS", 500);
  const int frames = envInt("TVM_BENCH_SEGMENTS_FRAMES", 0);
  const size_t overlap = size_t(envInt("TVM_BENCH_SEGMENTS_OVERLAP", 4));
  std::vector<int> counts;
  for (const std::string& c : split(envText("TVM_BENCH_SEGMENTS_COUNTS", "2,4")))
    counts.push_back(std::atoi(c.c_str()));
  for (const std::string& name :
       split(envText("TVM_BENCH_SEGMENTS_SEQUENCES", "gears,bcn,humanoid"))) {
    Sequence sequence;
    if (name == "humanoid") {
      sequence = humanoid(frames > 0 ? frames : 600, envInt("TVM_BENCH_SEGMENTS_VERTICES", 3000));
    } else {
      const std::filesystem::path folder = std::filesystem::path(TVM_SHARED_DATA) / name;
      if (!std::filesystem::exists(folder)) {
        std::printf("%s: not found beside the checkout, skipped\n", name.c_str());
        continue;
      }
      sequence = loadSequence(folder);
      if (frames > 0 && size_t(frames) < sequence.frames.size())
        sequence.frames.resize(size_t(frames));
    }
    benchSequence(name, sequence, settings, counts, overlap);
  }
  return 0;
}
