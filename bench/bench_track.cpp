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
// Frame 0's sampling (gears, and bcn's frame 0) at the same sizes: LloydMethod::Multilevel
// (coarse-to-fine, an option) against Plain (every Lloyd step on the full set, the default)
// in the same process, with wall and CPU time, steps, and — measured here, from a fresh
// nearest-center assignment — DFU, E_U, the largest distance of a center from its cell's
// centroid and the CVT energy (mean squared voxel-to-center distance).
// Options: --frames N (tracked frames per run, default 4), --runs 256:1000,512:2000,
// --only gears|humanoid|sampling, --full-per-voxel, --rest-weight L (the elastic term's λ;
// 0: the published update), --seeds N (frame 0 samplings per method, seeds 1…N; default 1).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "pipeline/formats/sequence_loader.h"
#include "pipeline/quality/tracking_quality.h"
#include "pipeline/track/lloyd_sampling.h"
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
  int seeds = 1;  // frame 0 samplings per method and size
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
    } else if (arg == "--seeds") {
      o.seeds = std::max(1, std::atoi(next().c_str()));
    } else if (arg == "--rest-weight") {
      o.restWeight = std::atof(next().c_str());
    } else {
      std::fprintf(stderr,
                   "usage: bench_track [--frames N] [--runs G:K,...] "
                   "[--only gears|humanoid|sampling] "
                   "[--full-per-voxel] [--rest-weight L] [--seeds N]\n");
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

struct SamplingFigures {
  double seconds = 0, cpu = 0, dfu = 0, energy = 0, offset = 0;  // offset in voxel sizes
  double cvt = 0;  // mean squared distance of a voxel to its center, voxel²
  int steps = 0, coarseSteps = 0;
};

SamplingFigures sample(const tvm::VoxelSet& voxels, tvm::LloydOptions options,
                       tvm::LloydMethod method) {
  options.method = method;
  const auto t = Clock::now();
  const std::clock_t cpuStart = std::clock();
  const tvm::LloydResult r = tvm::lloydSample(voxels, options);
  SamplingFigures figures;
  figures.seconds = since(t);
  figures.cpu = static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
  figures.steps = r.iterations;
  figures.coarseSteps = r.coarseIterations;
  const auto cells = tvm::assignToNearest(voxels.centers, r.centers);
  const auto moments = tvm::cellMoments(voxels, cells, options.centers, false);
  std::vector<int64_t> counts;
  for (int c = 0; c < options.centers; ++c) {
    counts.push_back(moments[c].count);
    if (moments[c].count == 0) continue;
    const double d = (r.centers.row(c).cast<double>().transpose() - moments[c].mean).norm();
    figures.energy += 0.5 * d * d;
    figures.offset = std::max(figures.offset, d / voxels.spec.voxelSize);
  }
  figures.dfu = tvm::dfu(counts);
  for (Eigen::Index v = 0; v < voxels.centers.rows(); ++v)
    figures.cvt += (voxels.centers.row(v) - r.centers.row(cells[v])).cast<double>().squaredNorm();
  figures.cvt /=
      static_cast<double>(voxels.centers.rows()) * voxels.spec.voxelSize * voxels.spec.voxelSize;
  return figures;
}

// Frame 0 sampled by both methods at every run size, for seeds 1…o.seeds (where a sampling
// settles depends on the seed: DFU differs from seed to seed by more than between methods).
void runSampling(const std::string& name, const tvm::Sequence& sequence, const Options& o) {
  for (const auto& [grid, K] : o.runs) {
    tvm::VoxelizerOptions voxelizer;
    voxelizer.resolution = grid;
    const tvm::VoxelSet voxels =
        tvm::voxelSetOf(tvm::FrameVoxelizer(sequence, voxelizer).voxelize(0));
    const double a2 = voxels.spec.voxelSize * voxels.spec.voxelSize;
    std::printf("\n%s frame 0 sampling, grid %d, %d centers (%lld voxels)\n", name.c_str(), grid, K,
                static_cast<long long>(voxels.centers.rows()));
    SamplingFigures sum[2];
    for (int seed = 1; seed <= o.seeds; ++seed) {
      tvm::LloydOptions options;
      options.centers = K;
      options.seed = static_cast<uint64_t>(seed);
      const SamplingFigures figures[2] = {sample(voxels, options, tvm::LloydMethod::Plain),
                                          sample(voxels, options, tvm::LloydMethod::Multilevel)};
      for (int m = 0; m < 2; ++m) {
        const SamplingFigures& f = figures[m];
        std::printf(
            "  seed %d %s %7.3f s (CPU %6.3f s) %4d steps (+%3d coarse)  DFU %.4f  "
            "E_U %.2e voxel²  largest centroid offset %.4f voxels  CVT energy %.4f voxel²\n",
            seed, m == 0 ? "plain     " : "multilevel", f.seconds, f.cpu, f.steps, f.coarseSteps,
            f.dfu, f.energy / a2, f.offset, f.cvt);
        sum[m].seconds += f.seconds, sum[m].cpu += f.cpu, sum[m].dfu += f.dfu / o.seeds;
        sum[m].energy += f.energy / o.seeds, sum[m].offset = std::max(sum[m].offset, f.offset);
      }
    }
    std::printf(
        "  plain / multilevel over %d seed(s): time %.2fx (CPU %.2fx)  mean DFU %.4f / %.4f  "
        "mean E_U %.2e / %.2e  worst offset %.4f / %.4f\n",
        o.seeds, sum[0].seconds / std::max(sum[1].seconds, 1e-9),
        sum[0].cpu / std::max(sum[1].cpu, 1e-9), sum[0].dfu, sum[1].dfu, sum[0].energy / a2,
        sum[1].energy / a2, sum[0].offset, sum[1].offset);
    std::fflush(stdout);
  }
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
                std::string(tvm::toString(r.insideTest[1])).c_str());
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
  const std::filesystem::path data(TVM_SHARED_DATA);
  for (const std::string name : {"gears", "bcn"}) {
    const bool track = name == "gears" && (o.only.empty() || o.only == "gears");
    if (!track && !(o.only.empty() || o.only == "sampling")) continue;
    if (!std::filesystem::exists(data / name)) {
      std::printf("%s: shared data not found beside the checkout, skipped\n", name.c_str());
      continue;
    }
    tvm::Sequence sequence = tvm::loadSequence(data / name);
    sequence.frames.resize(std::min<size_t>(sequence.frames.size(), o.frames));
    if (o.only.empty() || o.only == "sampling") runSampling(name, sequence, o);
    if (track) run(name, sequence, o);
  }
  if (o.only.empty() || o.only == "humanoid") {
    const tvm::Sequence sequence = humanoid(o.frames);
    std::printf("\nhumanoid: %lld vertices in frame 0\n",
                static_cast<long long>(sequence.frames[0].vertices.rows()));
    run("humanoid (open floor, 8 holes)", sequence, o);
  }
  return 0;
}
