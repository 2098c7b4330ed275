// The voxel grids' cache file (track/voxel_grids_file.h), with the checksum and key fixed up
// as for the metrics cache, so the fuzzer reaches the grids' layout. A damaged file reads as
// no grids and never throws; grids that read are used as the metrics use them (their key,
// cells of a few centers). Heap bound 32 × the input + 1 MiB (a column's runs cost more in
// memory than in the file).
#include <cstdint>
#include <cstring>
#include <string>

#include "pipeline/model/content_hash.h"
#include "pipeline/quality/center_metrics_file.h"
#include "pipeline/quality/nearest_center_counts.h"
#include "pipeline/track/voxel_grids_file.h"
#include "support/heap_bound.h"
#include "support/scratch_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const tvm::fuzz::HeapBound bound(size, 32, size_t{1} << 20);
  std::string bytes(reinterpret_cast<const char*>(data), size);
  if (bytes.size() >= 8) {
    const uint64_t sum = tvm::ContentHash().add(bytes.data(), bytes.size() - 8).value();
    std::memcpy(bytes.data() + bytes.size() - 8, &sum, 8);
  }
  uint64_t key = 0;
  if (bytes.size() >= 20) std::memcpy(&key, bytes.data() + 12, 8);
  const std::filesystem::path file = tvm::fuzz::writeScratch("voxels.bin", bytes);
  const std::optional<tvm::SequenceVoxels> voxels = tvm::readVoxelGridsFile(file, key);
  if (!voxels) return 0;
  (void)tvm::voxelGridsKey(voxels->grids);
  tvm::Points centers(2, 3);
  centers << 0.5f, 0.5f, 0.5f, 3.5f, 1.5f, 2.5f;
  for (const tvm::VoxelGrid& grid : voxels->grids)
    if (grid.occupiedCount() <= (int64_t{1} << 16)) (void)tvm::nearestCenterCounts(grid, centers);
  return 0;
}
