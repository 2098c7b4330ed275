// The metrics table's cache file (quality/center_metrics_file.h). The input's last 8 bytes are
// replaced by the checksum of the rest and its key is taken as the caller's, so the fuzzer
// reaches the table's layout instead of stopping at the checksum. A damaged file reads as no
// table and never throws; a table that reads is summarized and written as --json does. Heap
// bound 16 × the input + 1 MiB (the bytes, the table, its summaries).
#include <cstdint>
#include <cstring>
#include <string>

#include "pipeline/model/content_hash.h"
#include "pipeline/quality/center_metrics_file.h"
#include "pipeline/quality/center_metrics_json.h"
#include "support/heap_bound.h"
#include "support/scratch_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const tvm::fuzz::HeapBound bound(size, 16, size_t{1} << 20);
  std::string bytes(reinterpret_cast<const char*>(data), size);
  if (bytes.size() >= 8) {
    const uint64_t sum = tvm::ContentHash().add(bytes.data(), bytes.size() - 8).value();
    std::memcpy(bytes.data() + bytes.size() - 8, &sum, 8);
  }
  uint64_t key = 0;
  if (bytes.size() >= 20) std::memcpy(&key, bytes.data() + 12, 8);
  const std::filesystem::path file = tvm::fuzz::writeScratch("metrics.bin", bytes);
  const tvm::CachedCenterMetrics cached = tvm::readCenterMetricsFile(file, key);
  if (!cached.table) return 0;
  const auto frames = tvm::summarizeFrames(*cached.table);
  const auto summary = tvm::summarizeSequence(*cached.table, frames);
  (void)tvm::centerMetricsJson(*cached.table, frames, summary, 5).dump();
  return 0;
}
