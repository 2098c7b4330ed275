#include "app/cli/inspect_truth.h"

#include <filesystem>
#include <iomanip>
#include <iostream>

#include "pipeline/formats/centers_file.h"
#include "pipeline/formats/natural_order.h"
#include "pipeline/formats/sequence_loader.h"
#include "pipeline/model/error.h"

namespace tvm::cli {
namespace {

namespace fs = std::filesystem;

std::vector<Points> trackedCenters(const Sequence& sequence) {
  std::vector<Points> centers;
  for (const Frame& f : sequence.frames) {
    if (!f.centers) throw Error("inspect: the sequence has frames without centers");
    centers.push_back(*f.centers);
  }
  return centers;
}

std::vector<Points> readCentersFolder(const fs::path& folder, size_t frames) {
  if (!fs::is_directory(folder))
    throw Error("inspect: " + folder.string() + ": not a folder (expected true centers files)");
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder))
    if (centersFormatOf(entry.path()) != CentersFormat::None)
      names.push_back(entry.path().filename().string());
  sortByLastNumber(names);
  if (names.size() != frames)
    throw Error("inspect: " + folder.string() + ": " + std::to_string(names.size()) +
                " centers files for " + std::to_string(frames) +
                " frames (expected one per frame)");
  std::vector<Points> truth;
  for (const std::string& name : names)
    truth.push_back(readCenters(folder / name));
  return truth;
}

std::vector<Mesh> readSurfaces(const fs::path& folder, size_t frames) {
  const Sequence surface = loadSequence(folder);
  if (surface.frames.size() != frames)
    throw Error("inspect: " + folder.string() + ": " + std::to_string(surface.frames.size()) +
                " surface frames for " + std::to_string(frames) +
                " frames (expected one per frame)");
  std::vector<Mesh> meshes;
  for (const Frame& f : surface.frames)
    meshes.push_back({f.vertices, f.triangles});
  return meshes;
}

}  // namespace

std::optional<TruthReport> truthReportFor(const Sequence& tracked, const std::string& truthCenters,
                                          const std::string& truthSurface) {
  if (truthCenters.empty() && truthSurface.empty()) return std::nullopt;
  if (!truthCenters.empty() && !truthSurface.empty())
    throw Error("inspect: choose one of --truth-centers and --truth-surface");
  const std::vector<Points> centers = trackedCenters(tracked);
  TruthReport report;
  std::vector<Points> truth;
  if (!truthCenters.empty()) {
    truth = readCentersFolder(truthCenters, centers.size());
    report.source = "centers in " + truthCenters;
  } else {
    truth = carryBySurface(centers.front(), readSurfaces(truthSurface, centers.size()));
    report.source = "frame 0's centers carried by the surface in " + truthSurface;
  }
  try {
    report.drift = measureTruthDrift(centers, truth);
  } catch (const Error& e) {
    throw Error("inspect: " + (truthCenters.empty() ? truthSurface : truthCenters) + ": " +
                e.what());
  }
  report.loop = loopClosure(centers.front(), centers.back());
  report.trajectories = std::move(truth);
  return report;
}

void printTruthReport(const TruthReport& r, double spacing, double voxelSize) {
  const auto row = [](std::string_view label, const auto& value) {
    std::cout << std::left << std::setw(28) << label << value << "\n";
  };
  row("truth", r.source);
  row("truth drift RMS / spacing", std::to_string(r.drift.maxRms / spacing) + " (worst, frame " +
                                       std::to_string(r.drift.worstFrame) + "), " +
                                       std::to_string(r.drift.rms.back() / spacing) + " (last)");
  row("last vs first RMS / voxel", r.loop.rms / voxelSize);
}

nlohmann::json toJson(const TruthReport& r, double spacing, double voxelSize) {
  nlohmann::json perFrame = nlohmann::json::array();
  for (double rms : r.drift.rms)
    perFrame.push_back(rms / spacing);
  return {{"source", r.source},
          {"drift_rms_per_frame_spacings", perFrame},
          {"drift_rms_max_spacings", r.drift.maxRms / spacing},
          {"worst_frame", r.drift.worstFrame},
          {"last_vs_first_rms_voxels", r.loop.rms / voxelSize},
          {"last_vs_first_max_voxels", r.loop.worst / voxelSize}};
}

}  // namespace tvm::cli
