// The metrics cache: a table written and read back is the same table, and it is used only for
// the key it was computed for; a missing, stale or damaged file is simply not used.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "pipeline/formats/file_bytes.h"
#include "pipeline/quality/center_metrics_file.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

using ::testing::HasSubstr;

VoxelGrid smallGrid(int z) {
  GridSpec spec;
  spec.dims = {3, 2, 8};
  return VoxelGrid(spec, {{{0, z}}, {{1, 3}, {4, 8}}, {}, {{2, 5}}, {{0, 1}}, {}});
}

struct Case {
  std::vector<Points> centers;
  std::vector<VoxelGrid> grids;
  Case() : centers(3, Points(4, 3)) {
    for (int f = 0; f < 3; ++f) {
      centers[f] << 0.5f, 0.5f, 1.5f, 2.5f, 1.5f, 6.5f, 1.5f, 0.5f, 3.5f, 0.5f + f, 1.5f, 0.5f;
      grids.push_back(smallGrid(4 + f));
    }
  }
};

TEST(QualityCenterMetricsFile, RoundTripsAndIsKeyedByCentersVoxelsAndOptions) {
  test::ScratchDir dir;
  Case c;
  std::vector<Points> truth = c.centers;
  CenterMetricsOptions options;
  options.truth = &truth;
  options.rigidityNeighbours = 3;
  const CenterMetricsTable table = measureCenterMetrics(c.centers, c.grids, options);
  const uint64_t key = centerMetricsKey(c.centers, voxelGridsKey(c.grids), options);
  const auto file = dir / "metrics.bin";
  writeCenterMetricsFile(file, key, table);
  const CachedCenterMetrics back = readCenterMetricsFile(file, key);
  ASSERT_TRUE(back.table) << back.whyNot;
  EXPECT_EQ(*back.table, table);
  EXPECT_TRUE(back.table->has(CenterMetric::GroundTruthError));

  // Moved centers, other voxels, other options: other keys, and the file is not used.
  std::vector<Points> moved = c.centers;
  moved[2](1, 2) += 1e-3f;
  std::vector<VoxelGrid> other = c.grids;
  other[1] = smallGrid(7);
  CenterMetricsOptions more = options;
  more.pcaComponents = 3;
  const uint64_t voxels = voxelGridsKey(c.grids);
  for (uint64_t stale : {centerMetricsKey(moved, voxels, options),
                         centerMetricsKey(c.centers, voxelGridsKey(other), options),
                         centerMetricsKey(c.centers, voxels, more),
                         centerMetricsKey(c.centers, voxels, CenterMetricsOptions{})}) {
    EXPECT_NE(stale, key);
    const CachedCenterMetrics miss = readCenterMetricsFile(file, stale);
    EXPECT_FALSE(miss.table);
    EXPECT_THAT(miss.whyNot, HasSubstr("other centers"));
  }
  EXPECT_EQ(readCenterMetricsFile(dir / "none.bin", key).whyNot, "no cache file");
}

TEST(QualityCenterMetricsFile, DamagedOrTruncatedFilesAreNotUsed) {
  test::ScratchDir dir;
  Case c;
  const CenterMetricsTable table = measureCenterMetrics(c.centers, c.grids);
  const auto file = dir / "metrics.bin";
  writeCenterMetricsFile(file, 42, table);
  const std::string bytes = readFileBytes(file);
  for (size_t at : {size_t{3}, size_t{30}, bytes.size() / 2, bytes.size() - 1}) {
    std::string damaged = bytes;
    damaged[at] ^= 0x20;
    std::ofstream(file, std::ios::binary) << damaged;
    const CachedCenterMetrics r = readCenterMetricsFile(file, 42);
    EXPECT_FALSE(r.table) << at;
    EXPECT_THAT(r.whyNot, HasSubstr("damaged")) << at;
  }
  for (size_t size : {size_t{0}, size_t{5}, bytes.size() - 9}) {
    std::ofstream(file, std::ios::binary) << bytes.substr(0, size);
    EXPECT_FALSE(readCenterMetricsFile(file, 42).table) << size;
  }
}

}  // namespace
}  // namespace tvm
