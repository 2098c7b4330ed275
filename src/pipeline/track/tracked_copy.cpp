#include "pipeline/track/tracked_copy.h"

#include <chrono>
#include <fstream>
#include <optional>

#include "pipeline/formats/sequence_writer.h"
#include "pipeline/model/error.h"
#include "pipeline/track/refinement.h"

namespace tvm {

nlohmann::json trackingReport(const TrackingSettings& settings, const TrackingResult& r,
                              const SequenceQuality& quality, double wallSeconds) {
  nlohmann::json frames = nlohmann::json::array();
  for (size_t f = 0; f < r.frames.size(); ++f) {
    nlohmann::json frame = {{"iterations", r.frames[f].iterations},
                            {"last_move", r.frames[f].lastMove},
                            {"uniformity_energy", r.frames[f].uniformityEnergy},
                            {"smoothness_energy", r.frames[f].smoothnessEnergy},
                            {"voxels", r.frames[f].voxels},
                            {"inside_test", insideTestName(r.insideTest[f])}};
    if (f < quality.frames.size()) {
      frame["dfu"] = quality.frames[f].dfu;
      frame["centers_outside"] = quality.frames[f].outside;
    }
    frames.push_back(std::move(frame));
  }
  const double n = r.frames.empty() ? 1.0 : static_cast<double>(r.frames.size());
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

TrackedCopy writeTrackedCopy(Sequence sequence, const TrackingSettings& settings,
                             CentersFormat format, const std::filesystem::path& target,
                             const std::filesystem::path& input, const Progress& progress) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  if (std::filesystem::exists(target))
    throw Error("track: output folder '" + target.string() + "' already exists");
  auto stage = [&](double from, double to) -> Progress {
    return [=](double f, std::string_view s) {
      return !progress || progress(from + (to - from) * f, s);
    };
  };
  TrackedCopy out;
  const SequenceVoxels voxels = voxelizeSequence(sequence, settings.voxelizer, stage(0.0, 0.35));
  const double voxelizeSeconds = std::chrono::duration<double>(Clock::now() - start).count();
  out.result = trackVoxels(voxels, settings, stage(0.35, settings.refinement ? 0.7 : 0.9));
  out.result.seconds.voxelize = voxelizeSeconds;
  std::optional<RefinementResult> refined;
  if (settings.refinement) {
    refined =
        refineTracking(voxels, out.result.centers, settings, *settings.refinement, stage(0.7, 0.9));
    out.result.centers = refined->centers;
    out.result.transforms = refined->transforms;
  }

  for (size_t f = 0; f < sequence.frames.size(); ++f) {
    Frame& frame = sequence.frames[f];
    frame.centers = out.result.centers[f];
    frame.centerTransforms = out.result.transforms[f];
    frame.centersFileName.clear();
    frame.transformsFileName.clear();
  }
  sequence.centersFormat = format == CentersFormat::Xyz ? CentersFormat::Xyz : CentersFormat::Bin;
  out.quality = measureQuality(sequence, voxels.grids, {}, stage(0.9, 0.95));
  out.folder = saveSequence(sequence, target, input, stage(0.95, 1.0));
  out.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  nlohmann::json report = trackingReport(settings, out.result, out.quality, out.seconds);
  if (refined) report["refinement_result"] = toJson(*refined);
  std::ofstream(out.folder / "tracking.json") << report.dump(2) << "\n";
  return out;
}

}  // namespace tvm
