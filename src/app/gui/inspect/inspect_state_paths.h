#pragma once
// Where the Inspect mode keeps a folder's state: beside the folder's autosave and paint mask
// in the application data folder (edit_autosave.h), never in the input folder, which may be
// read-only. One file each, named after the folder's path hash.
#include <QString>
#include <filesystem>

namespace tvm {

// The metrics table's cache (center_metrics_file.h).
std::filesystem::path metricsCachePath(const QString& folder);
// The voxel grids' cache (voxel_grids_file.h).
std::filesystem::path voxelCachePath(const QString& folder);
// The folder's review.json as the workstation last wrote it (review_file.h).
std::filesystem::path reviewStatePath(const QString& folder);

}  // namespace tvm
