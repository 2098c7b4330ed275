// `tvm track <seq> [--centers K] [--grid N] [--seed S] … [--resume <folder>]`: volume
// tracking; writes a tracked copy of the sequence (centers and per-center transforms) with
// tracking.json as a new folder, frame by frame: Ctrl-C keeps the finished frames (the
// folder's tracking.json says incomplete) and `--resume <folder>` continues them with the
// run's own parameters. With --refine the copy is written at the end, all at once. Frames that
// stopped at the iteration cap before converging are named in a warning on stderr.
#include <tbb/global_control.h>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include "app/cli/commands.h"
#include "app/cli/enum_option.h"
#include "app/cli/progress_bar.h"
#include "app/cli/segmented_track.h"
#include "app/cli/stale_temporaries_report.h"
#include "app/farm/child_process.h"
#include "pipeline/formats/centers_file.h"
#include "pipeline/formats/sequence_loader.h"
#include "pipeline/formats/sequence_writer.h"
#include "pipeline/model/error.h"
#include "pipeline/runs/tracking_run.h"
#include "pipeline/track/convergence_report.h"

namespace tvm::cli {

namespace {

struct TrackArguments {
  std::string sequence;
  std::string out;
  std::string resume;
  std::string inside = enumDefault(insideTestNames(), VoxelizerOptions{}.insideTest);
  std::string format = enumDefault(centersFormatNames(), CentersFormat::Bin);
  std::string filter = enumDefault(affinityFilterNames(), TrackingSettings{}.filter);
  std::string firstCenters;
  bool perFrameVoxelSize = false;
  bool quiet = false;
  SegmentedTrack segmented;
  int threads = 0;
  TrackingSettings settings;
  CLI::App* command = nullptr;
};

// Options that set a tracking parameter, with where toJson(settings) keeps it.
struct ParameterOption {
  const char* name;
  const char* pointer;
};
constexpr ParameterOption kParameters[] = {
    {"--centers", "/sampling/centers"},
    {"--grid", "/voxelization/grid"},
    {"--seed", "/sampling/seed"},
    {"--lloyd-iterations", "/sampling/iterations"},
    {"--inside", "/voxelization/inside_test"},
    {"--per-frame-voxel-size", "/voxelization/sequence_voxel_size"},
    {"--beta", "/tracking/beta"},
    {"--rest-weight", "/tracking/rest_shape_weight"},
    {"--rest-tolerance", "/tracking/rest_shape_tolerance"},
    {"--rest-blend", "/tracking/rest_shape_blend"},
    {"--anderson", "/tracking/anderson_depth"},
    {"--debris-cells", "/tracking/debris_cells"},
    {"--rigid-guess", "/tracking/rigid_extrapolation"},
    {"--max-iterations", "/tracking/max_iterations"},
    {"--max-iterations-first", "/tracking/max_iterations_first_step"},
    {"--convergence", "/tracking/convergence"},
    {"--alpha", "/tracking/alpha"},
    {"--filter", "/tracking/filter"},
    {"--refine", "/refinement"},
};

// A resumed run takes its parameters from the folder; one given again must agree.
void checkResumeParameters(const TrackArguments& a, const InterruptedRun& run) {
  if (!a.out.empty()) throw Error("track: --resume continues in its own folder (drop --out)");
  const nlohmann::json given = toJson(a.settings), stored = toJson(run.settings);
  for (const ParameterOption& p : kParameters) {
    if (a.command->count(p.name) == 0) continue;
    const nlohmann::json::json_pointer at(p.pointer);
    if (given.at(at) != stored.at(at))
      throw Error("track: " + std::string(p.name) + " " + given.at(at).dump() +
                  " differs from the interrupted run's " + stored.at(at).dump() + " (" + a.resume +
                  "/tracking.json); resume with its parameters or start a new run");
  }
  if (a.command->count("--format") > 0 &&
      enumOption("track", "--format", centersFormatNames(), a.format) != run.format)
    throw Error("track: --format " + a.format + " differs from the interrupted run's (" + a.resume +
                "/tracking.json)");
}

// After the run: frames that stopped at the iteration cap, from the tracking.json just
// written (it holds every frame's figures, also those of a resumed run's earlier part).
void warnIfNotConverged(const std::filesystem::path& folder) {
  std::ifstream in(folder / "tracking.json");
  const nlohmann::json report = nlohmann::json::parse(in, nullptr, false);
  const std::optional<ConvergenceReport> convergence = convergenceReport(report);
  if (!convergence || convergence->converged()) return;
  std::cerr << "warning: " << describeConvergence(*convergence)
            << " (--max-iterations, --max-iterations-first, --convergence); tvm inspect "
            << folder.string() << " measures the result\n";
}

// `--segments N` (and a worker's `--segment k`): tracked in overlapping segments, stitched.
void runSegmented(const TrackArguments& a, const CentersFormat format, const Progress& progress) {
  if (!a.resume.empty() || a.settings.refinement || !a.firstCenters.empty())
    throw Error(
        "track: --segments cannot be used with --resume (run the same command again), "
        "--refine or --first-centers");
  if (a.segmented.segment >= 0 && a.out.empty())
    throw Error("track: --segment needs the --out of the whole run");
  const std::filesystem::path input = a.sequence;
  const std::filesystem::path target =
      a.out.empty() ? defaultSaveFolder(input, std::chrono::system_clock::now())
                    : std::filesystem::path(a.out);
  if (a.segmented.segment < 0) removeStaleTemporariesBeside(target);
  const Sequence sequence = loadSequence(input);
  SegmentedTrack options = a.segmented;
  options.workerArguments = withoutWorkerOptions(invocationArguments());
  options.workerArguments.front() = farm::selfExecutable().string();
  runSegmentedTrack(sequence, a.settings, format, input, target, options, progress);
}

void run(TrackArguments a) {
  std::optional<tbb::global_control> threadLimit;
  if (a.threads > 0)
    threadLimit.emplace(tbb::global_control::max_allowed_parallelism,
                        static_cast<size_t>(a.threads));
  const std::filesystem::path input = a.sequence;
  a.settings.voxelizer.insideTest = enumOption("track", "--inside", insideTestNames(), a.inside);
  a.settings.voxelizer.sequenceVoxelSize = !a.perFrameVoxelSize;
  const CentersFormat givenFormat = enumOption("track", "--format", centersFormatNames(), a.format);
  a.settings.filter = enumOption("track", "--filter", affinityFilterNames(), a.filter);
  if (a.segmented.segments > 1 || a.segmented.segment >= 0) {
    ProgressBar bar("track", a.quiet);
    runSegmented(a, givenFormat, bar.callback());
    return;
  }
  std::optional<InterruptedRun> interrupted;
  std::filesystem::path target;
  if (!a.resume.empty()) {
    interrupted = readInterruptedRun(a.resume);
    checkResumeParameters(a, *interrupted);
    a.settings = interrupted->settings;
    target = a.resume;
  } else {
    target = a.out.empty() ? defaultSaveFolder(input, std::chrono::system_clock::now())
                           : std::filesystem::path(a.out);
    if (std::filesystem::exists(target))
      throw Error("track: output folder '" + target.string() + "' already exists");
    removeStaleTemporariesBeside(target);
  }
  const CentersFormat format = interrupted ? interrupted->format : givenFormat;

  ProgressBar bar("track", a.quiet);
  const Progress progress = bar.callback();
  auto stage = [&](double from, double to) -> Progress {
    return [=](double f, std::string_view s) { return progress(from + (to - from) * f, s); };
  };
  const auto start = std::chrono::steady_clock::now();
  Sequence sequence = loadSequence(input, stage(0.0, 0.1));
  const int frames = sequence.frameCount();
  std::filesystem::path written;
  SequenceQuality quality;
  double voxelSize = 0;
  std::optional<Points> firstCenters;
  if (!a.firstCenters.empty()) {
    if (interrupted) throw Error("track: --first-centers starts a run; a resumed run has its own");
    if (a.settings.refinement) throw Error("track: --first-centers cannot be used with --refine");
    firstCenters = readCenters(a.firstCenters);
  }
  const Points* given = firstCenters ? &*firstCenters : nullptr;
  try {
    const TrackingRun run = interrupted
                                ? resumeTrackingRun(sequence, target, stage(0.1, 1.0))
                                : trackIntoNewFolder(std::move(sequence), a.settings, format,
                                                     target, input, stage(0.1, 1.0), given);
    written = run.folder;
    quality = run.quality;
    voxelSize = run.result.voxelSize;
  } catch (const Cancelled&) {
    bar.finish();
    if (std::filesystem::exists(target / "tracking.json"))
      std::cerr << "track: interrupted; the finished frames are in " << target.string()
                << ", continue with: tvm track " << a.sequence << " --resume " << target.string()
                << "\n";
    throw;
  }
  bar.finish();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << written.string() << ": " << a.settings.sampling.centers << " centers tracked over "
            << frames << " frames (grid " << a.settings.voxelizer.resolution << ", voxel "
            << voxelSize << ", seed " << a.settings.sampling.seed << "), DFU " << quality.meanDfu
            << ", " << quality.totalOutside << " centers outside, " << seconds << " s\n";
  warnIfNotConverged(written);
}

}  // namespace

// Long but flat: one option per tracking parameter, each with its help text.
void addTrackCommand(CLI::App& app) {
  auto* command = app.add_subcommand(
      "track",
      "Track volume centers through a sequence and save a tracked copy (centers, per-center "
      "transforms, tracking.json) as a new folder, frame by frame (Ctrl-C keeps the finished "
      "frames; --resume continues them)");
  auto a = std::make_shared<TrackArguments>();
  a->command = command;
  TrackingSettings& s = a->settings;
  command->add_option("sequence", a->sequence, "Sequence folder")->required();
  command->add_option("--out", a->out, "Output folder (default: <seq>_<timestamp> beside it)");
  command->add_option("--resume", a->resume,
                      "Continue the interrupted run in this output folder (its parameters)");
  command->add_option("--centers", s.sampling.centers, "Centers K")->capture_default_str();
  command->add_option("--grid", s.voxelizer.resolution, "Voxels along the longest side")
      ->capture_default_str();
  command->add_option("--seed", s.sampling.seed, "Seed of the first frame's sampling")
      ->capture_default_str();
  command
      ->add_option("--lloyd-iterations", s.sampling.iterations,
                   "Lloyd steps on frame 0 (at most: stops when no center moves more than "
                   "0.002 voxel)")
      ->capture_default_str();
  command->add_option("--inside", a->inside, "Inside test: " + insideTestNames().expected())
      ->capture_default_str();
  command->add_flag("--per-frame-voxel-size", a->perFrameVoxelSize,
                    "Voxelize each frame on its own grid, the reference tracker's (parity voxels "
                    "then match its own bit for bit; default: one voxel size for all frames)");
  command->add_option("--beta", s.beta, "Data term weight β")->capture_default_str();
  command
      ->add_option("--rest-weight", s.restShapeWeight,
                   "Weight λ of the elastic term pulling neighbourhoods back to frame 0's shape "
                   "(0: the published method)")
      ->capture_default_str();
  command
      ->add_option("--rest-tolerance", s.restShapeTolerance,
                   "Voxels of deviation from frame 0's shape at which the elastic term lets go "
                   "(weight λ exp(−(e/τ)²))")
      ->capture_default_str();
  command
      ->add_option("--rest-blend", s.restShapeBlend,
                   "Blend the elastic term into the shape prior, so the data term keeps its "
                   "share β/(1 + β) (false: add it as a third term)")
      ->capture_default_str();
  command
      ->add_option("--anderson", s.andersonDepth,
                   "Anderson acceleration of each frame's iteration: steps combined (0: plain, "
                   "over-relaxed)")
      ->capture_default_str();
  command
      ->add_option("--rigid-guess", s.rigidExtrapolation,
                   "First guess of a frame from each neighbourhood's last rigid motion (false: "
                   "each center's last displacement)")
      ->capture_default_str();
  command
      ->add_option("--debris-cells", s.debrisCells,
                   "Leave out components of inside voxels smaller than this many mean cells (a "
                   "scan's floating debris; 0: track every voxel)")
      ->capture_default_str();
  command->add_option("--first-centers", a->firstCenters,
                      "Frame 0's centers from this file (.xyz or .bin; K lines) instead of "
                      "sampling them");
  command->add_option("--max-iterations", s.maxIterations, "Tracking iterations per frame")
      ->capture_default_str();
  command
      ->add_option("--max-iterations-first", s.maxIterationsFirstStep,
                   "Tracking iterations on frame 1 (no earlier motion to extrapolate)")
      ->capture_default_str();
  command->add_option("--convergence", s.convergence, "Stop below this move (× voxel size)")
      ->capture_default_str();
  command->add_option("--alpha", s.alpha, "Affinity temporal filter α")->capture_default_str();
  command->add_option("--filter", a->filter, "Affinity filter: " + affinityFilterNames().expected())
      ->capture_default_str();
  command->add_option("--format", a->format, "Centers files: " + centersFormatNames().expected())
      ->capture_default_str();
  command->add_flag("--quiet", a->quiet, "No progress bar");
  command
      ->add_option("--segments", a->segmented.segments,
                   "Track as this many overlapping segments in parallel worker processes, then "
                   "stitch them (a rerun continues unfinished segments)")
      ->capture_default_str();
  command
      ->add_option("--overlap", a->segmented.overlap,
                   "Frames each segment reaches into the next, where their centers are matched")
      ->capture_default_str();
  command->add_option("--segment", a->segmented.segment,
                      "Track only this segment (0-based) of --segments into <out>.segments/ (a "
                      "farm node's share; no stitching)");
  command->add_option("--workers", a->segmented.workers,
                      "Segment worker processes at once (default: as many as cores)");
  command->add_option("--threads", a->threads,
                      "Threads of this process (default: all cores; segment workers: cores / "
                      "workers)");
  command->add_flag(
      "--refine", [a](std::int64_t) { a->settings.refinement = RefinementOptions{}; },
      "Then drop the most irregular centers and refine forward + backward over the whole "
      "sequence (written at the end, not resumable)");
  command->callback([a] { run(*a); });
}

}  // namespace tvm::cli
