// Volume tracking cost, seconds per frame by stage (voxelize, assign, Kabsch + update,
// affinities; frame 0's Lloyd sampling apart), at grid 256 / 1000 centers and grid 512 / 2000
// centers, on the published `gears` (when ../shared/data is there) and on a generated ~20k-
// vertex humanoid opened at the floor with holes (so it takes the winding-number path).
// Baselines measured in the same process:
//   assign — a fresh k-d tree query of every voxel plus a full cell-sum pass per iteration
//            (what the incremental assignment replaces), timed on frame 1's voxels and
//            centers, times the run's mean iterations per frame;
//   voxelize (humanoid) — the fast winding number evaluated at every voxel, timed on a
//            sample of the columns and scaled to the whole grid (the full run takes minutes
//            at 512: --full-per-voxel runs it).
// Options: --frames N (tracked frames per run, default 4), --runs 256:1000,512:2000,
// --only gears|humanoid, --full-per-voxel, --rest-weight L (the elastic term's λ; 0: the
// published update).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "pipeline/formats/sequence_loader.h"
#include "pipeline/track/tracker.h"
#include "pipeline/track/voxel_cells.h"
#include "pipeline/track/winding_voxelizer.h"
#include "synth/humanoid_generator.h"

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

struct Options {
  int frames = 4;
  std::vector<std::pair<int, int>> runs = {{256, 1000}, {512, 2000}};
  std::string only;
  bool fullPerVoxel = false;
  double restWeight = tvm::TrackingSettings{}.restShapeWeight;
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto next = [&] {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bench_track: %s needs a value\n", arg.c_str());
        std::exit(2);
      }
      return std::string(argv[++i]);
    };
    if (arg == "--frames") {
      o.frames = std::max(2, std::atoi(next().c_str()));
    } else if (arg == "--runs") {
      o.runs.clear();
      const std::string list = next();
      for (size_t at = 0; at < list.size();) {
        const size_t end = std::min(list.find(',', at), list.size());
        int grid = 0, centers = 0;
        if (std::sscanf(list.substr(at, end - at).c_str(), "%d:%d", &grid, &centers) == 2)
          o.runs.emplace_back(grid, centers);
        at = end + 1;
      }
    } else if (arg == "--only") {
      o.only = next();
    } else if (arg == "--full-per-voxel") {
      o.fullPerVoxel = true;
    } else if (arg == "--rest-weight") {
      o.restWeight = std::atof(next().c_str());
    } else {
      std::fprintf(stderr,
                   "usage: bench_track [--frames N] [--runs G:K,...] [--only gears|humanoid] "
                   "[--full-per-voxel] [--rest-weight L]\n");
      std::exit(2);
    }
  }
  return o;
}

tvm::Sequence humanoid(int frames) {
  tvm::synth::SynthOptions o;
  o.clip = tvm::synth::Clip::Walk;
  // A clip long enough that consecutive frames move as a capture does (30 fps); the first
  // `frames` are tracked.
  o.frames = std::max(frames, 60);
  o.vertices = 20000;
  o.defects.openFloor = true;
  o.defects.holes = 8;
  const tvm::synth::SynthSample sample = tvm::synth::synthesize(o);
  tvm::Sequence sequence;
  sequence.name = "humanoid-walk-open";
  sequence.frames.resize(static_cast<size_t>(frames));
  for (size_t f = 0; f < sequence.frames.size(); ++f) {
    sequence.frames[f].vertices = sample.meshes[f].vertices;
    sequence.frames[f].triangles = sample.meshes[f].triangles;
  }
  return sequence;
}

// Seconds of a fresh query + cell sums on one frame's voxels (the per-iteration baseline).
double freshAssignSeconds(const tvm::VoxelSet& voxels, const tvm::Points& centers) {
  const auto t = Clock::now();
  const auto cells = tvm::assignToNearest(voxels.centers, centers);
  const auto moments = tvm::cellMoments(voxels, cells, static_cast<int>(centers.rows()), false);
  (void)moments;
  return since(t);
}

// The per-voxel fast winding number on every `stride`-th column, scaled to all columns.
double perVoxelWindingSeconds(const tvm::Mesh& mesh, const tvm::GridSpec& spec, int stride) {
  // Every stride-th slab of columns along x: the same voxel centres as the full grid's.
  const auto t = Clock::now();
  int64_t columns = 0;
  for (int i = 0; i < spec.dims.x(); i += stride) {
    tvm::GridSpec slab = spec;
    slab.origin.x() = spec.origin.x() + i * spec.voxelSize;
    slab.dims.x() = 1;
    (void)tvm::voxelizeByWindingNumberPerVoxel(mesh, slab);
    columns += spec.dims.y();
  }
  const double seconds = since(t);
  return seconds * static_cast<double>(spec.dims.x()) * spec.dims.y() / columns;
}

void run(const std::string& name, const tvm::Sequence& sequence, const Options& o) {
  for (const auto& [grid, K] : o.runs) {
    tvm::TrackingSettings settings;
    settings.voxelizer.resolution = grid;
    settings.sampling.centers = K;
    settings.restShapeWeight = o.restWeight;
    const auto start = Clock::now();
    const std::clock_t cpuStart = std::clock();
    const tvm::TrackingResult r = tvm::trackSequence(sequence, settings);
    const double wall = since(start);
    const double cpu = static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
    double load[1] = {0};
    ::getloadavg(load, 1);
    const double n = static_cast<double>(sequence.frames.size() - 1);  // frames after 0
    double iterations = 0;
    for (size_t f = 1; f < r.frames.size(); ++f)
      iterations += r.frames[f].iterations / n;

    // Baselines on frame 1.
    const tvm::FrameVoxelizer voxelizer(sequence, settings.voxelizer);
    const tvm::VoxelGrid grid1 = voxelizer.voxelize(1);
    const tvm::VoxelSet voxels = tvm::voxelSetOf(grid1);
    const double fresh = freshAssignSeconds(voxels, r.centers[1]);
    const double baselineAssign = fresh * iterations;
    const double assign = r.seconds.assign / n;
    // Frame 0's voxelization is inside r.seconds.voxelize too: per frame over all frames.
    const double voxelize = r.seconds.voxelize / (n + 1);
    const double kabsch = r.seconds.kabsch / n, affinity = r.seconds.affinity / n;
    const double perFrame = voxelize + assign + kabsch + affinity;
    std::printf("\n%s, grid %d, %d centers, %zu frames (%lld voxels in frame 1, %s)\n",
                name.c_str(), grid, K, sequence.frames.size(),
                static_cast<long long>(voxels.centers.rows()),
                tvm::insideTestName(r.insideTest[1]).c_str());
    std::printf(
        "  seconds per frame: voxelize %.3f  assign %.3f  kabsch %.3f  affinity %.3f"
        "  = %.3f  (%.1f iterations/frame)\n",
        voxelize, assign, kabsch, affinity, perFrame, iterations);
    std::printf("  iterations by frame (last move, voxels):");
    for (size_t f = 1; f < r.frames.size(); ++f)
      std::printf(" %d (%.3f)", r.frames[f].iterations, r.frames[f].lastMove / r.voxelSize);
    std::printf("\n");
    std::printf(
        "  frame 0 Lloyd sampling (%d steps): %.2f s; run: wall %.1f s, CPU %.1f s "
        "(%.2f of 2 cores; load average %.1f)\n",
        r.frames[0].iterations, r.seconds.sample, wall, cpu, cpu / wall, load[0]);
    std::printf(
        "  assign baseline (fresh query + cell sums, %.3f s/iteration): %.3f s/frame"
        " -> %.1fx\n",
        fresh, baselineAssign, baselineAssign / std::max(assign, 1e-9));
    std::printf("  per frame with the baseline assignment: %.3f s -> %.2fx\n",
                perFrame - assign + baselineAssign,
                (perFrame - assign + baselineAssign) / std::max(perFrame, 1e-9));
    if (r.insideTest[1] == tvm::InsideTest::WindingNumber) {
      const tvm::Mesh mesh{sequence.frames[1].vertices, sequence.frames[1].triangles};
      const tvm::GridSpec spec = voxelizer.spec(1);
      auto t = Clock::now();
      tvm::WindingVoxelizerStats stats;
      const tvm::VoxelGrid hierarchical = tvm::voxelizeByWindingNumber(mesh, spec, 2.0, &stats);
      const double fast = since(t);
      double perVoxel = 0;
      const char* how = "estimated from 1/16 of the columns";
      if (o.fullPerVoxel) {
        t = Clock::now();
        const tvm::VoxelGrid direct = tvm::voxelizeByWindingNumberPerVoxel(mesh, spec);
        perVoxel = since(t);
        how = "full grid";
        std::printf("  per-voxel grid: %lld voxels inside, hierarchical %lld\n",
                    static_cast<long long>(direct.occupiedCount()),
                    static_cast<long long>(hierarchical.occupiedCount()));
      } else {
        perVoxel = perVoxelWindingSeconds(mesh, spec, 16);
      }
      std::printf(
          "  winding-number voxelization of frame 1: %.3f s (%lld cap triangles, %lld "
          "cap queries for %lld voxels); per-voxel baseline %.2f s (%s) -> %.0fx\n",
          fast, static_cast<long long>(stats.capTriangles),
          static_cast<long long>(stats.capEvaluations), static_cast<long long>(spec.dims.prod()),
          perVoxel, how, perVoxel / fast);
    }
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  const std::filesystem::path gears = std::filesystem::path(TVM_SHARED_DATA) / "gears";
  if (o.only.empty() || o.only == "gears") {
    if (std::filesystem::exists(gears)) {
      tvm::Sequence sequence = tvm::loadSequence(gears);
      sequence.frames.resize(std::min<size_t>(sequence.frames.size(), o.frames));
      run("gears", sequence, o);
    } else {
      std::printf("gears: shared data not found beside the checkout, skipped\n");
    }
  }
  if (o.only.empty() || o.only == "humanoid") {
    const tvm::Sequence sequence = humanoid(o.frames);
    std::printf("\nhumanoid: %lld vertices in frame 0\n",
                static_cast<long long>(sequence.frames[0].vertices.rows()));
    run("humanoid (open floor, 8 holes)", sequence, o);
  }
  return 0;
}
