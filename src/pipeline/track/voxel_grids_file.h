#pragma once
// A sequence's voxel grids cached in one file, so QA's metrics (and anything else that
// measures on the tracker's cells) need not voxelize again: voxelizing is the cost (seconds
// per frame at grid 512), measuring on cached grids a fraction of a second for the whole
// sequence. Binary, written atomically at a path the caller chooses (not the input folder),
// and used only for the same meshes and voxelizer options (voxelizationKey).
//
// Layout, little-endian: "TVMVOXEL", u32 version (1), u64 key, u32 frames, f64 shared voxel
// size, then per frame
// f64 origin × 3, f64 voxel size, i32 dims × 3, u8 inside test used, u32 run count R,
// u32 runs per column × (dims.x · dims.y), R × (i32 begin, i32 end); then u64 the content
// hash of every byte before it. About 8 bytes per run: ~0.3 MB per frame of a body at 256.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "pipeline/track/voxelizer.h"

namespace tvm {

// A hash of every frame's vertices and triangles and of the options.
uint64_t voxelizationKey(const Sequence& sequence, const VoxelizerOptions& options);

void writeVoxelGridsFile(const std::filesystem::path& file, uint64_t key,
                         const SequenceVoxels& voxels);
// Absent when the file is missing, damaged or made for another key (`whyNot` says which).
std::optional<SequenceVoxels> readVoxelGridsFile(const std::filesystem::path& file, uint64_t key,
                                                 std::string* whyNot = nullptr);

// The cached grids when `cache` holds this sequence's, else voxelizes and writes the cache
// (an empty path: no cache). `fromCache` says which happened.
SequenceVoxels voxelizeSequenceCached(const Sequence& sequence, const VoxelizerOptions& options,
                                      const std::filesystem::path& cache,
                                      const Progress& progress = {}, bool* fromCache = nullptr);

}  // namespace tvm
