// The tracking state an interrupted `tvm track` leaves (tracking_state.bin): written and read
// back exactly, and a damaged one is an Error naming the file, never an allocation sized by
// its damage.
#include "pipeline/track/tracking_checkpoint_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <iterator>

#include "pipeline/model/error.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

using ::testing::HasSubstr;

TrackingCheckpoint smallCheckpoint() {
  TrackingCheckpoint c;
  c.framesDone = 3;
  c.firstCenters = Points::Random(4, 3);
  c.previous = Points::Random(4, 3);
  c.beforePrevious = Points::Random(4, 3);
  c.affinityFilter = {0.25f, 0.5f};
  c.lastCells.resize(4);
  for (size_t i = 0; i < c.lastCells.size(); ++i) {
    c.lastCells[i].count = static_cast<int64_t>(i + 1);
    c.lastCells[i].mean = Eigen::Vector3d(1.0 * i, 2, 3);
    c.lastCells[i].second = Eigen::Matrix3d::Identity() * (i + 0.5);
  }
  return c;
}

std::string bytesOf(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void writeBytes(const std::filesystem::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary) << bytes;
}

std::string readError(const std::filesystem::path& file) {
  try {
    readTrackingCheckpoint(file);
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a tvm::Error";
  return {};
}

TEST(TrackTrackingCheckpointFile, RoundTripIsExact) {
  test::ScratchDir scratch;
  const TrackingCheckpoint c = smallCheckpoint();
  writeTrackingCheckpoint(scratch / "state.bin", c);
  const TrackingCheckpoint back = readTrackingCheckpoint(scratch / "state.bin");
  EXPECT_EQ(back.framesDone, c.framesDone);
  EXPECT_EQ(back.firstCenters, c.firstCenters);
  EXPECT_EQ(back.previous, c.previous);
  EXPECT_EQ(back.beforePrevious, c.beforePrevious);
  EXPECT_EQ(back.affinityFilter, c.affinityFilter);
  ASSERT_EQ(back.lastCells.size(), c.lastCells.size());
  EXPECT_EQ(back.lastCells[3].second, c.lastCells[3].second);
}

TEST(TrackTrackingCheckpointFile, CutShortNamesTheFileAndByte) {
  test::ScratchDir scratch;
  writeTrackingCheckpoint(scratch / "state.bin", smallCheckpoint());
  std::string bytes = bytesOf(scratch / "state.bin");
  bytes.resize(bytes.size() - 5);
  writeBytes(scratch / "state.bin", bytes);
  const std::string message = readError(scratch / "state.bin");
  EXPECT_THAT(message, HasSubstr("state.bin"));
  EXPECT_THAT(message, HasSubstr("cut short at byte"));
}

// A row count of 2^62 + 1: times 12 bytes it wraps around 2^64 to 12, which the old check
// let through before sizing a matrix of 2^62 rows (std::bad_alloc).
TEST(TrackTrackingCheckpointFile, ACountWhoseByteSizeWrapsIsCutShortNotAnAllocation) {
  test::ScratchDir scratch;
  writeTrackingCheckpoint(scratch / "state.bin", smallCheckpoint());
  std::string bytes = bytesOf(scratch / "state.bin");
  const uint64_t rows = (uint64_t{1} << 62) + 1;
  std::memcpy(bytes.data() + 16, &rows, sizeof rows);  // after the magic and framesDone
  writeBytes(scratch / "state.bin", bytes);
  std::string message;
  try {
    readTrackingCheckpoint(scratch / "state.bin");
  } catch (const Error& e) {
    message = e.what();
  }  // anything else (std::bad_alloc) fails the test
  EXPECT_THAT(message, HasSubstr("cut short"));
}

TEST(TrackTrackingCheckpointFile, NonFiniteCentersAreRejected) {
  test::ScratchDir scratch;
  TrackingCheckpoint c = smallCheckpoint();
  c.previous(2, 1) = std::numeric_limits<float>::quiet_NaN();
  writeTrackingCheckpoint(scratch / "state.bin", c);
  EXPECT_THAT(readError(scratch / "state.bin"), HasSubstr("not finite"));
}

}  // namespace
}  // namespace tvm
