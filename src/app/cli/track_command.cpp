// `tvm track <seq> [--centers K] [--grid N] [--seed S] …`: volume tracking; writes a tracked
// copy of the sequence (centers and per-center transforms) with tracking.json as a new folder.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/progress_bar.h"
#include "pipeline/formats/sequence_loader.h"
#include "pipeline/formats/sequence_writer.h"
#include "pipeline/model/error.h"
#include "pipeline/quality/tracking_quality.h"
#include "pipeline/track/tracker.h"

namespace tvm::cli {

namespace {

struct TrackArguments {
  std::string sequence;
  std::string out;
  std::string inside = "auto";
  std::string format = "bin";
  std::string filter = "iir";
  bool perFrameVoxelSize = false;
  bool quiet = false;
  TrackingSettings settings;
};

nlohmann::json resultJson(const TrackingSettings& settings, const TrackingResult& r,
                          const SequenceQuality& quality, double wallSeconds) {
  nlohmann::json frames = nlohmann::json::array();
  for (size_t f = 0; f < r.frames.size(); ++f)
    frames.push_back({{"iterations", r.frames[f].iterations},
                      {"last_move", r.frames[f].lastMove},
                      {"uniformity_energy", r.frames[f].uniformityEnergy},
                      {"smoothness_energy", r.frames[f].smoothnessEnergy},
                      {"voxels", r.frames[f].voxels},
                      {"inside_test", insideTestName(r.insideTest[f])},
                      {"dfu", quality.frames[f].dfu},
                      {"centers_outside", quality.frames[f].outside}});
  const double n = static_cast<double>(r.frames.size());
  return {
      {"settings", toJson(settings)},
      {"seed", settings.sampling.seed},
      {"voxel_size", r.voxelSize},
      {"mean_center_spacing", r.meanSpacing},
      {"affinity_pairs", r.affinityPairs},
      {"seconds",
       {{"wall", wallSeconds},
        {"voxelize", r.seconds.voxelize},
        {"sample", r.seconds.sample},
        {"assign", r.seconds.assign},
        {"kabsch", r.seconds.kabsch},
        {"affinity", r.seconds.affinity},
        {"per_frame", r.seconds.total() / n}}},
      {"metrics",
       {{"dfu_mean", quality.meanDfu},
        {"dfu_max", quality.maxDfu},
        {"centers_outside_max", quality.maxOutside},
        {"centers_outside_total", quality.totalOutside}}},
      {"frames", frames},
  };
}

void run(TrackArguments a) {
  const std::filesystem::path input = a.sequence;
  a.settings.voxelizer.insideTest = parseInsideTest(a.inside);
  a.settings.voxelizer.sequenceVoxelSize = !a.perFrameVoxelSize;
  if (a.format != "bin" && a.format != "xyz")
    throw Error("track: unknown centers format '" + a.format + "' (expected bin or xyz)");
  if (a.filter != "iir" && a.filter != "min")
    throw Error("track: unknown affinity filter '" + a.filter + "' (expected iir or min)");
  a.settings.filter = a.filter == "iir" ? AffinityFilter::Iir : AffinityFilter::Min;
  const std::filesystem::path target =
      a.out.empty() ? defaultSaveFolder(input, std::chrono::system_clock::now())
                    : std::filesystem::path(a.out);
  if (std::filesystem::exists(target))
    throw Error("track: output folder '" + target.string() + "' already exists");

  const auto start = std::chrono::steady_clock::now();
  ProgressBar bar("track", a.quiet);
  const Progress progress = bar.callback();
  auto stage = [&](double from, double to) -> Progress {
    return [=](double f, std::string_view s) { return progress(from + (to - from) * f, s); };
  };
  Sequence sequence = loadSequence(input, stage(0.0, 0.1));
  const SequenceVoxels voxels = voxelizeSequence(sequence, a.settings.voxelizer, stage(0.1, 0.4));
  const double voxelizeSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  TrackingResult result = trackVoxels(voxels, a.settings, stage(0.4, 0.9));
  result.seconds.voxelize = voxelizeSeconds;

  for (size_t f = 0; f < sequence.frames.size(); ++f) {
    Frame& frame = sequence.frames[f];
    frame.centers = result.centers[f];
    frame.centerTransforms = result.transforms[f];
    frame.centersFileName.clear();
    frame.transformsFileName.clear();
  }
  sequence.centersFormat = a.format == "bin" ? CentersFormat::Bin : CentersFormat::Xyz;
  const SequenceQuality quality = measureQuality(sequence, voxels.grids);
  const std::filesystem::path written = saveSequence(sequence, target, input, stage(0.9, 1.0));
  bar.finish();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::ofstream(written / "tracking.json")
      << resultJson(a.settings, result, quality, seconds).dump(2) << "\n";
  std::cout << written.string() << ": " << a.settings.sampling.centers << " centers tracked over "
            << sequence.frameCount() << " frames (grid " << a.settings.voxelizer.resolution
            << ", voxel " << result.voxelSize << ", seed " << a.settings.sampling.seed << "), DFU "
            << quality.meanDfu << ", " << quality.totalOutside << " centers outside, " << seconds
            << " s\n";
}

}  // namespace

void addTrackCommand(CLI::App& app) {
  auto* command = app.add_subcommand(
      "track",
      "Track volume centers through a sequence and save a tracked copy (centers, per-center "
      "transforms, tracking.json) as a new folder");
  auto a = std::make_shared<TrackArguments>();
  TrackingSettings& s = a->settings;
  command->add_option("sequence", a->sequence, "Sequence folder")->required();
  command->add_option("--out", a->out, "Output folder (default: <seq>_<timestamp> beside it)");
  command->add_option("--centers", s.sampling.centers, "Centers K")->capture_default_str();
  command->add_option("--grid", s.voxelizer.resolution, "Voxels along the longest side")
      ->capture_default_str();
  command->add_option("--seed", s.sampling.seed, "Seed of the first frame's sampling")
      ->capture_default_str();
  command->add_option("--lloyd-iterations", s.sampling.iterations, "Lloyd steps on frame 0")
      ->capture_default_str();
  command->add_option("--inside", a->inside, "Inside test: auto, parity or winding")
      ->capture_default_str();
  command->add_flag("--per-frame-voxel-size", a->perFrameVoxelSize,
                    "Size each frame's voxels from its own box (default: one size for all)");
  command->add_option("--beta", s.beta, "Data term weight β")->capture_default_str();
  command->add_option("--max-iterations", s.maxIterations, "Tracking iterations per frame")
      ->capture_default_str();
  command->add_option("--convergence", s.convergence, "Stop below this move (× voxel size)")
      ->capture_default_str();
  command->add_option("--alpha", s.alpha, "Affinity temporal filter α")->capture_default_str();
  command->add_option("--filter", a->filter, "Affinity filter: iir or min")->capture_default_str();
  command->add_option("--format", a->format, "Centers files: bin or xyz")->capture_default_str();
  command->add_flag("--quiet", a->quiet, "No progress bar");
  command->callback([a] { run(*a); });
}

}  // namespace tvm::cli
