#include "pipeline/formats/off_format.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "formats_test_helpers.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

using test::errorMessage;
using ::testing::HasSubstr;

std::string offError(std::string_view text) {
  return errorMessage([&] { parseOff(text, "bad.off"); });
}

TEST(FormatsOff, HeaderCommentsAndPolygons) {
  const Mesh mesh = parseOff(
      "OFF\n# a comment\n\n4 1 0\n0 0 0\n1 0 0 # trailing\n1 1 0\n0 1 0\n4 0 1 2 3 255 0 0\n",
      "q.off");
  ASSERT_EQ(mesh.vertices.rows(), 4);
  ASSERT_EQ(mesh.triangles.rows(), 2);
  EXPECT_EQ(mesh.triangles.row(1), Eigen::RowVector3i(0, 2, 3));
}

TEST(FormatsOff, HeaderIsOptionalAndCountsMayShareItsLine) {
  EXPECT_EQ(parseOff("3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "t.off").triangles.rows(), 1);
  EXPECT_EQ(parseOff("OFF 3 1\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n3 0 1 2\r\n", "t.off").vertices.rows(),
            3);
}

TEST(FormatsOff, RoundTripIsBitExact) {
  test::ScratchDir dir;
  const Mesh mesh = test::awkwardMesh(5);
  writeOff(dir / "m.off", mesh);
  const Mesh back = readOff(dir / "m.off");
  EXPECT_TRUE(test::sameBits(mesh.vertices, back.vertices));
  EXPECT_EQ(mesh.triangles, back.triangles);
}

TEST(FormatsOff, MalformedNumberNamesFileAndLine) {
  const std::string msg = offError("OFF\n3 1 0\n0 0 0\n1 q 0\n0 1 0\n3 0 1 2\n");
  EXPECT_THAT(msg, HasSubstr("bad.off:4"));
  EXPECT_THAT(msg, HasSubstr("malformed number 'q'"));
}

TEST(FormatsOff, MalformedCountsLine) {
  const std::string msg = offError("OFF\nthree 1 0\n");
  EXPECT_THAT(msg, HasSubstr("bad.off:2"));
  EXPECT_THAT(msg, HasSubstr("malformed vertex count 'three'"));
}

TEST(FormatsOff, TooFewCoordinates) {
  const std::string msg = offError("OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n");
  EXPECT_THAT(msg, HasSubstr("bad.off:4"));
  EXPECT_THAT(msg, HasSubstr("wrong field count"));
}

TEST(FormatsOff, IndexOutOfRange) {
  const std::string msg = offError("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
  EXPECT_THAT(msg, HasSubstr("bad.off:6"));
  EXPECT_THAT(msg, HasSubstr("vertex index 3 out of range (expected 0..2)"));
}

TEST(FormatsOff, TruncatedFile) {
  const std::string msg = offError("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_THAT(msg, HasSubstr("bad.off"));
  EXPECT_THAT(msg, HasSubstr("expected 2 faces"));
}

TEST(FormatsOff, HugeCountIsReportedNotAllocated) {
  const std::string msg = offError("OFF\n99999999999 1 0\n0 0 0\n");
  EXPECT_THAT(msg, HasSubstr("bad.off:2"));
  EXPECT_THAT(msg, HasSubstr("vertex count 99999999999 does not fit"));
}

TEST(FormatsOff, NanCoordinate) {
  const std::string msg = offError("OFF\n3 1 0\n0 0 0\n1 0 0\n0 inf 0\n3 0 1 2\n");
  EXPECT_THAT(msg, HasSubstr("bad.off:5"));
  EXPECT_THAT(msg, HasSubstr("not finite"));
}

TEST(FormatsOff, NoFacesIsAnEmptyMesh) {
  EXPECT_THAT(offError("OFF\n1 0 0\n0 0 0\n"), HasSubstr("empty mesh"));
}

}  // namespace
}  // namespace tvm
