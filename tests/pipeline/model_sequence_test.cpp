// Sequence::validate enforces the data model's one rule about centers, naming the frame.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "enum_names_checks.h"
#include "pipeline/model/error.h"
#include "pipeline/model/sequence.h"

namespace tvm {
namespace {

using ::testing::HasSubstr;

Frame triangleFrame(std::string name) {
  Frame frame;
  frame.vertices.resize(3, 3);
  frame.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  frame.triangles.resize(1, 3);
  frame.triangles << 0, 1, 2;
  frame.meshFileName = std::move(name);
  return frame;
}

std::string validationMessage(const Sequence& sequence) {
  try {
    sequence.validate();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Sequence, AcceptsFramesWithoutCenters) {
  Sequence sequence;
  sequence.frames = {triangleFrame("a_0.obj"), triangleFrame("a_1.obj")};
  EXPECT_NO_THROW(sequence.validate());
  EXPECT_FALSE(sequence.hasCenters());
  EXPECT_EQ(sequence.centersPerFrame(), 0);
}

TEST(Sequence, RejectsCentersInSomeFramesOnly) {
  Sequence sequence;
  sequence.frames = {triangleFrame("a_0.obj"), triangleFrame("a_1.obj")};
  sequence.frames[0].centers = Points::Zero(4, 3);
  const std::string message = validationMessage(sequence);
  EXPECT_THAT(message, HasSubstr("frame 1"));
  EXPECT_THAT(message, HasSubstr("a_1.obj"));
  EXPECT_THAT(message, HasSubstr("has no centers"));
}

TEST(Sequence, RejectsDifferentCenterCountsNamingBoth) {
  Sequence sequence;
  sequence.frames = {triangleFrame("a_0.obj"), triangleFrame("a_1.obj")};
  sequence.frames[0].centers = Points::Zero(4, 3);
  sequence.frames[1].centers = Points::Zero(5, 3);
  const std::string message = validationMessage(sequence);
  EXPECT_THAT(message, HasSubstr("frame 1"));
  EXPECT_THAT(message, HasSubstr("5 centers"));
  EXPECT_THAT(message, HasSubstr("expected 4"));
}

TEST(Sequence, RejectsEmptyMeshAndBadIndices) {
  Sequence sequence;
  sequence.frames = {triangleFrame("a_0.obj")};
  sequence.frames[0].triangles(0, 2) = 3;
  EXPECT_THAT(validationMessage(sequence), HasSubstr("out of range"));
  sequence.frames[0].triangles.resize(0, 3);
  EXPECT_THAT(validationMessage(sequence), HasSubstr("empty mesh"));
  sequence.frames.clear();
  EXPECT_THAT(validationMessage(sequence), HasSubstr("no frames"));
}

TEST(ModelSequence, CentersFormatsAreNamedByTheirExtension) {
  test::expectEnumNames(centersFormatNames(), "centers format",
                        {{CentersFormat::Bin, "bin"}, {CentersFormat::Xyz, "xyz"}});
  EXPECT_EQ(centersFormatNames().name(CentersFormat::None), "") << "no centers, no name";
}
}  // namespace
}  // namespace tvm
