#include "pipeline/formats/centers_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>

#include "formats_test_helpers.h"
#include "pipeline/formats/file_bytes.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

using test::errorMessage;
using ::testing::HasSubstr;

Points someCenters() {
  Points c = test::awkwardMesh(7).vertices;
  c(5, 2) = 1.0f / 3.0f;
  return c;
}

TEST(FormatsCenters, BinRoundTripIsBitExact) {
  test::ScratchDir dir;
  const Points centers = someCenters();
  writeCenters(dir / "c.bin", centers);
  EXPECT_EQ(std::filesystem::file_size(dir / "c.bin"), 4u + 12u * 6u);
  EXPECT_TRUE(test::sameBits(readCenters(dir / "c.bin"), centers));
}

TEST(FormatsCenters, XyzRoundTripIsBitExact) {
  test::ScratchDir dir;
  const Points centers = someCenters();
  writeCenters(dir / "c.XYZ", centers);
  EXPECT_TRUE(test::sameBits(readCenters(dir / "c.XYZ"), centers));
}

TEST(FormatsCenters, BinLayoutIsCountThenLittleEndianFloats) {
  std::string bytes(4 + 12, '\0');
  const int32_t count = 1;
  const float xyz[3] = {1.5f, -2.0f, 0.25f};
  std::memcpy(bytes.data(), &count, 4);  // this machine is little-endian (x86-64)
  std::memcpy(bytes.data() + 4, xyz, 12);
  const Points c = parseCentersBin(bytes, "c.bin");
  ASSERT_EQ(c.rows(), 1);
  EXPECT_EQ(c(0, 0), 1.5f);
  EXPECT_EQ(c(0, 1), -2.0f);
  EXPECT_EQ(c(0, 2), 0.25f);
}

TEST(FormatsCenters, TruncatedBinNamesCountAndBytes) {
  std::string bytes = formatCentersBin(someCenters());
  bytes.resize(bytes.size() - 5);
  const std::string msg = errorMessage([&] { parseCentersBin(bytes, "frame7.bin"); });
  EXPECT_THAT(msg, HasSubstr("frame7.bin"));
  EXPECT_THAT(msg, HasSubstr("header says 6 centers"));
  EXPECT_THAT(msg, HasSubstr("expected 76 bytes"));
  EXPECT_THAT(msg, HasSubstr("found 71"));
  EXPECT_THAT(msg, HasSubstr("truncated"));
}

TEST(FormatsCenters, OversizedBinNamesCountAndBytes) {
  std::string bytes = formatCentersBin(someCenters()) + "xyz";
  const std::string msg = errorMessage([&] { parseCentersBin(bytes, "frame7.bin"); });
  EXPECT_THAT(msg, HasSubstr("frame7.bin"));
  EXPECT_THAT(msg, HasSubstr("header says 6 centers, expected 76 bytes"));
  EXPECT_THAT(msg, HasSubstr("found 79"));
  EXPECT_THAT(msg, HasSubstr("oversized"));
}

TEST(FormatsCenters, BinShorterThanItsHeader) {
  const std::string msg = errorMessage([&] { parseCentersBin("ab", "tiny.bin"); });
  EXPECT_THAT(msg, HasSubstr("tiny.bin"));
  EXPECT_THAT(msg, HasSubstr("expected at least 4"));
}

TEST(FormatsCenters, BinNanNamesTheIndex) {
  Points centers = someCenters();
  centers(4, 1) = std::numeric_limits<float>::quiet_NaN();
  const std::string bytes = formatCentersBin(centers);
  const std::string msg = errorMessage([&] { parseCentersBin(bytes, "n.bin"); });
  EXPECT_THAT(msg, HasSubstr("n.bin"));
  EXPECT_THAT(msg, HasSubstr("center 4 is not finite"));
}

TEST(FormatsCenters, XyzMalformedLineNamesLineAndText) {
  const std::string msg =
      errorMessage([&] { parseCentersXyz("0 0 0\n1 2 3\n4 five 6\n", "c.xyz"); });
  EXPECT_THAT(msg, HasSubstr("c.xyz:3"));
  EXPECT_THAT(msg, HasSubstr("'4 five 6'"));
  EXPECT_THAT(msg, HasSubstr("expected x y z"));
}

TEST(FormatsCenters, XyzWrongFieldCount) {
  const std::string msg = errorMessage([&] { parseCentersXyz("0 0 0\n1 2\n", "c.xyz"); });
  EXPECT_THAT(msg, HasSubstr("c.xyz:2"));
  EXPECT_THAT(msg, HasSubstr("wrong field count: 2 numbers"));
}

TEST(FormatsCenters, XyzInfiniteNamesTheLine) {
  const std::string msg = errorMessage([&] { parseCentersXyz("0 0 0\n1 -inf 3\n", "c.xyz"); });
  EXPECT_THAT(msg, HasSubstr("c.xyz:2"));
  EXPECT_THAT(msg, HasSubstr("center 1 is not finite"));
}

TEST(FormatsCenters, XyzToleratesCrlfBlankLinesAndCommas) {
  const Points c = parseCentersXyz("0 0 0\r\n\r\n1,2,3\r\n4;5;6", "c.xyz");
  ASSERT_EQ(c.rows(), 3);
  EXPECT_EQ(c(2, 2), 6.0f);
}

TEST(FormatsCenters, UnknownExtension) {
  test::ScratchDir dir;
  EXPECT_THAT(errorMessage([&] { readCenters(dir / "c.txt"); }),
              HasSubstr("expected .bin or .xyz"));
}

}  // namespace
}  // namespace tvm
