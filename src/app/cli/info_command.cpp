// `tvm info <folder> [--json]`: what a sequence holds, and how clean its meshes are.
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli/commands.h"
#include "app/cli/progress_bar.h"
#include "pipeline/formats/sequence_loader.h"
#include "pipeline/model/sequence_summary.h"

namespace tvm::cli {

namespace {

uintmax_t bytesOnDisk(const std::filesystem::path& folder) {
  uintmax_t bytes = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(folder))
    if (entry.is_regular_file()) bytes += entry.file_size();
  return bytes;
}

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
  auto& out = std::cout;
  const auto size = s.boundsMax - s.boundsMin;
  out << "sequence            " << sequence.name << "\n"
      << "frames              " << s.frames << " at " << s.fps << " fps ("
      << (s.fps > 0 ? s.frames / s.fps : 0.0) << " s)\n"
      << "vertices per frame  " << rangeText(s.vertices) << "\n"
      << "triangles per frame " << rangeText(s.triangles) << "\n"
      << "connectivity        " << (s.connectivityChanges ? "changes between frames" : "constant")
      << "\n"
      << "centers per frame   "
      << (s.centersPerFrame > 0 ? std::to_string(s.centersPerFrame) : "none (needs tracking)")
      << "\n"
      << "bounding box        [" << s.boundsMin.x() << ", " << s.boundsMin.y() << ", "
      << s.boundsMin.z() << "] – [" << s.boundsMax.x() << ", " << s.boundsMax.y() << ", "
      << s.boundsMax.z() << "]  (size " << size.x() << " × " << size.y() << " × " << size.z()
      << ")\n"
      << "boundary edges      " << rangeText(s.boundaryEdges)
      << (s.watertight() ? "  (watertight)" : "  (not watertight)") << "\n"
      << "components          " << rangeText(s.components) << "\n"
      << "non-manifold edges  " << rangeText(s.nonManifoldEdges) << "\n"
      << "degenerate triangles " << rangeText(s.degenerateTriangles) << "\n"
      << "bytes on disk       " << bytes << " (" << bytes / 1e6 << " MB)\n";
  for (const auto& warning : warnings)
    out << "warning: " << warning << "\n";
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
    const uintmax_t bytes = bytesOnDisk(*folder);
    if (*json)
      std::cout << toJson(sequence, summary, bytes, warnings).dump(2) << "\n";
    else
      printHuman(sequence, summary, bytes, warnings);
  });
}

}  // namespace tvm::cli
