#include "pipeline/runs/tracked_copy.h"

#include <chrono>
#include <optional>

#include "pipeline/formats/atomic_file.h"
#include "pipeline/formats/sequence_writer.h"
#include "pipeline/model/error.h"
#include "pipeline/runs/tracking_report.h"
#include "pipeline/track/refinement.h"

namespace tvm {

nlohmann::json trackingReport(const Sequence& sequence, const TrackingSettings& settings,
                              CentersFormat format, const std::filesystem::path& input,
                              const TrackingResult& result, const SequenceQuality& quality,
                              double wallSeconds) {
  nlohmann::json report = newTrackingReport(sequence, settings, format, input);
  for (size_t f = 0; f < result.frames.size(); ++f)
    setTrackedFrame(report, result, f);
  setTrackingFigures(report, result, result.seconds, wallSeconds);
  setTrackingQuality(report, quality);
  return report;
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
  // The report goes into the temporary folder: the tracked copy never lacks it.
  out.folder = saveSequence(
      sequence, target, input, stage(0.95, 1.0), [&](const std::filesystem::path& folder) {
        out.seconds = std::chrono::duration<double>(Clock::now() - start).count();
        nlohmann::json report = trackingReport(sequence, settings, sequence.centersFormat, input,
                                               out.result, out.quality, out.seconds);
        if (refined) report["refinement_result"] = toJson(*refined);
        writeFileAtomically(folder / "tracking.json", report.dump(2) + "\n");
      });
  return out;
}

}  // namespace tvm
