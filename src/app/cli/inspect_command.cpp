// `tvm inspect <seq> [--grid N] [--json]`: tracking-quality report of a tracked sequence
// (cell-size uniformity DFU and centers outside the volume, per frame and overall).
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/progress_bar.h"
#include "pipeline/formats/sequence_loader.h"
#include "pipeline/quality/tracking_quality.h"

namespace tvm::cli {

namespace {

struct InspectArguments {
  std::string sequence;
  std::string inside = "auto";
  VoxelizerOptions voxelizer;
  bool json = false;
  bool quiet = false;
};

void run(InspectArguments a) {
  a.voxelizer.insideTest = parseInsideTest(a.inside);
  ProgressBar bar("inspect", a.quiet || a.json);
  const Progress progress = bar.callback();
  const Sequence sequence =
      loadSequence(a.sequence, [&](double f, std::string_view s) { return progress(0.3 * f, s); });
  const SequenceQuality q =
      measureQuality(sequence, a.voxelizer,
                     [&](double f, std::string_view s) { return progress(0.3 + 0.7 * f, s); });
  bar.finish();
  if (a.json) {
    nlohmann::json frames = nlohmann::json::array();
    for (const FrameQuality& f : q.frames)
      frames.push_back({{"dfu", f.dfu},
                        {"centers_outside", f.outside},
                        {"voxels", f.voxels},
                        {"empty_cells", f.emptyCells}});
    const nlohmann::json out = {
        {"name", sequence.name},
        {"frames", sequence.frameCount()},
        {"centers_per_frame", sequence.centersPerFrame()},
        {"grid", a.voxelizer.resolution},
        {"dfu", {{"mean", q.meanDfu}, {"max", q.maxDfu}}},
        {"centers_outside", {{"max", q.maxOutside}, {"total", q.totalOutside}}},
        {"per_frame", frames}};
    std::cout << out.dump(2) << "\n";
    return;
  }
  const auto row = [](std::string_view label, const auto& value) {
    std::cout << std::left << std::setw(22) << label << value << "\n";
  };
  row("sequence", sequence.name);
  row("frames", sequence.frameCount());
  row("centers per frame", sequence.centersPerFrame());
  row("grid", a.voxelizer.resolution);
  row("DFU mean", q.meanDfu);
  row("DFU max", q.maxDfu);
  row("centers outside max", q.maxOutside);
  row("centers outside total", q.totalOutside);
}

}  // namespace

void addInspectCommand(CLI::App& app) {
  auto* command = app.add_subcommand(
      "inspect", "Report how well a sequence is tracked (DFU, centers outside the volume)");
  auto a = std::make_shared<InspectArguments>();
  a->voxelizer.resolution = 256;
  command->add_option("sequence", a->sequence, "Tracked sequence folder")->required();
  command->add_option("--grid", a->voxelizer.resolution, "Voxels along the longest side")
      ->capture_default_str();
  command->add_option("--inside", a->inside, "Inside test: auto, parity or winding")
      ->capture_default_str();
  command->add_flag("--json", a->json, "Machine-readable output on stdout");
  command->add_flag("--quiet", a->quiet, "No progress bar");
  command->callback([a] { run(*a); });
}

}  // namespace tvm::cli
