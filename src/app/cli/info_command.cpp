// `tvm info <folder> [--json]`: what a sequence holds, and how clean its meshes are. Its
// bytes on disk are those of the sequence's own files (sequence_files.h), not of whatever
// else the folder holds.
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli/commands.h"
#include "app/cli/progress_bar.h"
#include "pipeline/formats/sequence_files.h"
#include "pipeline/formats/sequence_loader.h"
#include "pipeline/model/sequence_summary.h"

namespace tvm::cli {

namespace {

template <typename T>
std::string rangeText(const Range<T>& range) {
  std::ostringstream text;
  text << range.min;
  if (range.max != range.min) text << "–" << range.max;
  return text.str();
}

template <typename T>
nlohmann::json rangeJson(const Range<T>& range) {
  return {{"min", range.min}, {"max", range.max}};
}

nlohmann::json toJson(const Sequence& sequence, const SequenceSummary& s, uintmax_t bytes,
                      const std::vector<std::string>& warnings) {
  return {
      {"name", sequence.name},
      {"frames", s.frames},
      {"fps", s.fps},
      {"vertices", rangeJson(s.vertices)},
      {"triangles", rangeJson(s.triangles)},
      {"connectivity_changes", s.connectivityChanges},
      {"centers_per_frame", s.centersPerFrame},
      {"has_center_transforms",
       !sequence.frames.empty() && sequence.frames.front().centerTransforms.has_value()},
      {"bounds",
       {{"min", {s.boundsMin.x(), s.boundsMin.y(), s.boundsMin.z()}},
        {"max", {s.boundsMax.x(), s.boundsMax.y(), s.boundsMax.z()}}}},
      {"boundary_edges", rangeJson(s.boundaryEdges)},
      {"watertight", s.watertight()},
      {"components", rangeJson(s.components)},
      {"non_manifold_edges", rangeJson(s.nonManifoldEdges)},
      {"degenerate_triangles", rangeJson(s.degenerateTriangles)},
      {"bytes_on_disk", bytes},
      {"warnings", warnings},
  };
}

void printHuman(const Sequence& sequence, const SequenceSummary& s, uintmax_t bytes,
                const std::vector<std::string>& warnings) {
  const auto row = [](std::string_view label, const auto& value) {
    std::cout << std::left << std::setw(22) << label << value << "\n";
  };
  const auto point = [](const Eigen::Vector3f& p) {
    std::ostringstream text;
    text << "[" << p.x() << ", " << p.y() << ", " << p.z() << "]";
    return text.str();
  };
  const Eigen::Vector3f extent = s.boundsMax - s.boundsMin;
  std::ostringstream frames, bounds;
  frames << s.frames << " at " << s.fps << " fps (" << (s.fps > 0 ? s.frames / s.fps : 0.0)
         << " s)";
  bounds << point(s.boundsMin) << " – " << point(s.boundsMax) << "  (size " << extent.x() << " × "
         << extent.y() << " × " << extent.z() << ")";

  row("sequence", sequence.name);
  row("frames", frames.str());
  row("vertices per frame", rangeText(s.vertices));
  row("triangles per frame", rangeText(s.triangles));
  row("connectivity", s.connectivityChanges ? "changes between frames" : "constant");
  row("centers per frame",
      s.centersPerFrame > 0 ? std::to_string(s.centersPerFrame) : "none (needs tracking)");
  row("bounding box", bounds.str());
  row("boundary edges",
      rangeText(s.boundaryEdges) + (s.watertight() ? "  (watertight)" : "  (not watertight)"));
  row("components", rangeText(s.components));
  row("non-manifold edges", rangeText(s.nonManifoldEdges));
  row("degenerate triangles", rangeText(s.degenerateTriangles));
  std::ostringstream size;
  size << bytes << " (" << std::fixed << std::setprecision(1) << bytes / 1e6 << " MB)";
  row("bytes on disk", size.str());
  for (const auto& warning : warnings)
    std::cerr << "warning: " << warning << "\n";
}

}  // namespace

void addInfoCommand(CLI::App& app) {
  auto* command = app.add_subcommand("info", "Describe a sequence: sizes, ranges, topology");
  auto folder = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  command->add_option("folder", *folder, "Sequence folder")->required();
  command->add_flag("--json", *json, "Machine-readable output");
  command->callback([folder, json] {
    std::vector<std::string> warnings;
    Sequence sequence;
    {
      ProgressBar bar("loading", *json);
      sequence = loadSequence(*folder, bar.callback(), &warnings);
    }
    const SequenceSummary summary = summarize(sequence);
    const uintmax_t bytes = sequenceBytesOnDisk(*folder, sequence);
    if (*json)
      std::cout << toJson(sequence, summary, bytes, warnings).dump(2) << "\n";
    else
      printHuman(sequence, summary, bytes, warnings);
  });
}

}  // namespace tvm::cli
