// The voxel grids' cache: grids written and read back are the same grids, used only for the
// same meshes and voxelizer options; a damaged file is not used.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "pipeline/formats/file_bytes.h"
#include "pipeline/track/voxel_grids_file.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

using ::testing::HasSubstr;

// A closed tetrahedron per frame, moving along x.
Sequence tetrahedra(int frames) {
  Sequence s;
  for (int f = 0; f < frames; ++f) {
    Frame frame;
    frame.vertices.resize(4, 3);
    frame.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
    frame.vertices.col(0).array() += 0.1f * f;
    frame.triangles.resize(4, 3);
    frame.triangles << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
    s.frames.push_back(frame);
  }
  return s;
}

TEST(TrackVoxelGridsFile, RoundTripsAndIsKeyedByMeshesAndOptions) {
  test::ScratchDir dir;
  const Sequence s = tetrahedra(3);
  VoxelizerOptions options;
  options.resolution = 20;
  const auto file = dir / "voxels.bin";
  bool cached = true;
  const SequenceVoxels first = voxelizeSequenceCached(s, options, file, {}, &cached);
  EXPECT_FALSE(cached);
  ASSERT_GT(first.grids[0].occupiedCount(), 0);
  const SequenceVoxels second = voxelizeSequenceCached(s, options, file, {}, &cached);
  EXPECT_TRUE(cached);
  ASSERT_EQ(second.grids.size(), 3u);
  for (size_t f = 0; f < 3; ++f) {
    EXPECT_TRUE(second.grids[f] == first.grids[f]) << f;
    EXPECT_EQ(second.testUsed[f], first.testUsed[f]);
  }
  EXPECT_EQ(second.voxelSize, first.voxelSize);

  Sequence moved = s;
  moved.frames[1].vertices(2, 1) += 0.01f;
  VoxelizerOptions finer = options;
  finer.resolution = 21;
  std::string why;
  EXPECT_FALSE(readVoxelGridsFile(file, voxelizationKey(moved, options), &why));
  EXPECT_THAT(why, HasSubstr("other meshes"));
  EXPECT_FALSE(readVoxelGridsFile(file, voxelizationKey(s, finer), &why));

  std::string bytes = readFileBytes(file);
  bytes[bytes.size() / 2] ^= 1;
  std::ofstream(file, std::ios::binary) << bytes;
  EXPECT_FALSE(readVoxelGridsFile(file, voxelizationKey(s, options), &why));
  EXPECT_THAT(why, HasSubstr("damaged"));
  // A damaged cache is voxelized anew and rewritten.
  voxelizeSequenceCached(s, options, file, {}, &cached);
  EXPECT_FALSE(cached);
  EXPECT_TRUE(readVoxelGridsFile(file, voxelizationKey(s, options)));
}

}  // namespace
}  // namespace tvm
