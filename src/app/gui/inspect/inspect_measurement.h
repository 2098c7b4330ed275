#pragma once
// What the Inspect mode measures of a tracked sequence, on a worker: the voxel grids the
// sequence was tracked on (tracking.json's voxelization, else `tvm track`'s default), from
// the folder's voxel cache when it holds them, then the per-center metrics table from the
// metrics cache when it was made for these centers and grids — so a reopen is instant and an
// edit (new centers, new meshes) measures again. Both caches are written after measuring.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pipeline/model/progress.h"
#include "pipeline/model/sequence.h"
#include "pipeline/quality/frame_summary.h"
#include "pipeline/track/voxelizer.h"

namespace tvm {

struct InspectCaches {
  std::filesystem::path voxels, metrics;  // empty: not cached
};

struct InspectMeasurement {
  CenterMetricsTable table;
  std::vector<FrameSummary> frames;
  MetricsOverall summary;
  SequenceVoxels voxels;  // for drawing a center's cell
  VoxelizerOptions voxelizer;
  std::string gridFrom;  // "tracking.json" or "default"
  nlohmann::json tracking;
  bool voxelsFromCache = false, metricsFromCache = false;
};

// `folder`/tracking.json, or null when it is missing or not JSON.
nlohmann::json readTrackingJson(const std::filesystem::path& folder);
// tracking.json's settings.voxelization over `tvm track`'s defaults; `from` says which.
VoxelizerOptions voxelizationOf(const nlohmann::json& tracking, std::string* from = nullptr);

// Throws Error when the sequence has no centers, Cancelled when `progress` returns false.
InspectMeasurement measureForInspect(const Sequence& sequence, const std::filesystem::path& folder,
                                     const InspectCaches& caches, const Progress& progress);

}  // namespace tvm
