// Surface attributes in the model: triangle ranges of materials and groups, colour bytes, and
// Sequence::validate rejecting attributes that do not fit their frame, naming the frame.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "formats_test_helpers.h"
#include "pipeline/model/sequence.h"
#include "support/textured_sequence.h"

namespace tvm {
namespace {

using Kind = FaceStatement::Kind;
using ::testing::HasSubstr;

TEST(ModelSurfaceAttributes, RangesOfAKindRunUntilTheNextOfItsKind) {
  SurfaceAttributes a;
  a.statements = {{Kind::Group, 2, "a"}, {Kind::Material, 2, "m"}, {Kind::Group, 2, "b"},
                  {Kind::Group, 6, "c"}, {Kind::Material, 9, "n"}, {Kind::Group, 10, "d"}};
  const std::vector<TriangleRange> groups = a.ranges(Kind::Group, 10);
  ASSERT_EQ(groups.size(), 3u);
  EXPECT_EQ(groups[0].name, "");  // before the first g
  EXPECT_EQ(groups[0].end, 2);
  EXPECT_EQ(groups[1].name, "b");  // a later statement at the same triangle wins
  EXPECT_EQ(groups[1].first, 2);
  EXPECT_EQ(groups[1].end, 6);
  EXPECT_EQ(groups[2].name, "c");
  EXPECT_EQ(groups[2].end, 10);
  const std::vector<TriangleRange> materials = a.ranges(Kind::Material, 10);
  ASSERT_EQ(materials.size(), 3u);
  EXPECT_EQ(materials[1].name, "m");
  EXPECT_EQ(materials[2].first, 9);
  EXPECT_TRUE(a.ranges(Kind::Object, 0).empty());
  EXPECT_EQ(a.ranges(Kind::Object, 4).size(), 1u);
}

TEST(ModelSurfaceAttributes, ColourBytesFromEitherType) {
  VertexColors c;
  c.type = VertexColors::Type::Float32;
  c.values.resize(1, 3);
  c.values << 0.5f, 1.5f, -0.25f;
  EXPECT_EQ(c.byte(0, 0), 128);
  EXPECT_EQ(c.byte(0, 1), 255);
  EXPECT_EQ(c.byte(0, 2), 0);
  EXPECT_EQ(c.byte(0, 3), 255);  // no alpha: opaque
  c.type = VertexColors::Type::UInt8;
  c.values << 12, 255, 0;
  EXPECT_EQ(c.byte(0, 0), 12);
}

std::string validationError(const std::function<void(SurfaceAttributes&)>& damage) {
  Sequence s = test::makeTexturedSequence({.frames = 2, .colors = true});
  auto a = std::make_shared<SurfaceAttributes>(*s.frames[1].surface);
  damage(*a);
  s.frames[1].surface = a;
  return test::errorMessage([&] { s.validate(); });
}

TEST(ModelSurfaceAttributes, ValidateNamesTheFrameWhoseAttributesDoNotFit) {
  EXPECT_THAT(validationError([](SurfaceAttributes& a) { a.texCorners(3, 1) = 999; }),
              HasSubstr("frame 1 (frame_0001.obj): texture coordinate index out of range"));
  EXPECT_THAT(validationError([](SurfaceAttributes& a) { a.normalCorners(0, 0) = -2; }),
              HasSubstr("normal index out of range (expected -1..80)"));
  EXPECT_THAT(validationError([](SurfaceAttributes& a) {
                a.texCorners.conservativeResize(a.texCorners.rows() - 1, 3);
              }),
              HasSubstr("127 triangles of texture coordinate indices for 128 triangles"));
  EXPECT_THAT(
      validationError([](SurfaceAttributes& a) { a.colors.values.conservativeResize(5, 3); }),
      HasSubstr("5 × 3 colours for 81 vertices"));
  EXPECT_THAT(validationError([](SurfaceAttributes& a) {
                a.statements.push_back({Kind::Group, 3, "x"});
              }),
              HasSubstr("a face statement at triangle 3"));
  Sequence fine = test::makeTexturedSequence({.frames = 2, .colors = true});
  EXPECT_NO_THROW(fine.validate());
}

}  // namespace
}  // namespace tvm
