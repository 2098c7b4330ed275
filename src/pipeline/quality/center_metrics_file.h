#pragma once
// The metrics table's cache file, so a folder measured once reopens at once: binary, written
// atomically (formats/atomic_file.h) at a path the caller chooses (the workstation keeps it
// with its per-folder state; the input folder is never written and may be read-only). The
// file holds the key it was computed for — a hash of the centers, of the voxels they were
// measured on and of the options — and is used only when the caller's key is the same, so
// moved centers (an edit, a new tracking) or another grid invalidate it.
//
// Layout, little-endian: "TVMQAMET", u32 version (1), u64 key, i32 frames F, i32 centers K,
// u32 mask of the metrics present (bit index(metric)), f64 mean spacing, f64 voxel size,
// i32 PCA components, i32 rigidity neighbours, f64 PCA energy, f64 PCA residual energy,
// F × i64 frame voxels, F·K × i32 cell voxels, then per metric present in index order
// F·K × f32 values, then u64 the content hash of every byte before it.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/quality/center_metrics.h"

namespace tvm {

// The key of the table measureCenterMetrics(centers, grids, options) gives, from the centers,
// the truth (when given), the options and `voxelsKey` (voxelGridsKey of the grids, or any
// key that changes when they do).
uint64_t centerMetricsKey(const std::vector<Points>& centers, uint64_t voxelsKey,
                          const CenterMetricsOptions& options);
// A hash of the grids' placement and inside voxels.
uint64_t voxelGridsKey(const std::vector<VoxelGrid>& grids);

// Throws Error naming the file when it cannot be written.
void writeCenterMetricsFile(const std::filesystem::path& file, uint64_t key,
                            const CenterMetricsTable& table);

struct CachedCenterMetrics {
  std::optional<CenterMetricsTable> table;  // absent: measure again
  std::string whyNot;  // why absent: "no cache file", "computed for other centers", "damaged"
};
// Never throws for a missing, stale or damaged file: the cache is then simply not used.
CachedCenterMetrics readCenterMetricsFile(const std::filesystem::path& file, uint64_t key);

}  // namespace tvm
