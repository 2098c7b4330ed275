#include "pipeline/formats/tracker_transforms.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "formats_test_helpers.h"
#include "pipeline/formats/tracker_file_name.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

using test::errorMessage;
using ::testing::HasSubstr;

std::vector<RigidTransform> someTransforms(int count) {
  std::vector<RigidTransform> out(count);
  for (int i = 0; i < count; ++i) {
    out[i].rotation = Eigen::AngleAxisf(0.1f * i + 0.3f, Eigen::Vector3f(1, 2, 3).normalized())
                          .toRotationMatrix();
    out[i].translation = Eigen::Vector3f(0.1f * i, -1.0f / 3.0f, 1e-7f * i);
  }
  return out;
}

TEST(FormatsTrackerTransforms, FileNamesOfTheReferenceTracker) {
  const auto centers = parseTrackerFileName("mesh_000res_1000_007.bin");
  ASSERT_TRUE(centers);
  EXPECT_EQ(centers->prefix, "mesh_000");
  EXPECT_EQ(centers->kind, "res");
  EXPECT_EQ(centers->centers, 1000);
  EXPECT_EQ(centers->index, "007");
  EXPECT_EQ(formatTrackerFileName(*centers), "mesh_000res_1000_007.bin");
  const auto transform = parseTrackerFileName("mesh_000transform_1000_12.txt");
  ASSERT_TRUE(transform);
  EXPECT_EQ(transform->kind, "transform");
  EXPECT_FALSE(parseTrackerFileName("mesh_0001.obj"));
  EXPECT_FALSE(parseTrackerFileName("mesh_000res_x_1.bin"));
}

TEST(FormatsTrackerTransforms, RoundTripIsBitExact) {
  test::ScratchDir dir;
  const auto transforms = someTransforms(5);
  writeTrackerTransforms(dir / "mesh_000transform_5_003.txt", transforms);
  const auto back = readTrackerTransforms(dir / "mesh_000transform_5_003.txt");
  ASSERT_EQ(back.size(), 5u);
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(back[i].rotation, transforms[i].rotation);
    EXPECT_EQ(back[i].translation, transforms[i].translation);
  }
}

TEST(FormatsTrackerTransforms, RowMajorRotationThenTranslationAnySeparator) {
  const auto t = parseTrackerTransforms("1;2;3\n4,5,6\r\n7 8\t9;\n10 11 12\n", "t.txt", 1);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].rotation(0, 1), 2.0f);
  EXPECT_EQ(t[0].rotation(1, 0), 4.0f);
  EXPECT_EQ(t[0].translation, Eigen::Vector3f(10, 11, 12));
}

TEST(FormatsTrackerTransforms, CountMustEqualKOfTheName) {
  test::ScratchDir dir;
  writeTrackerTransforms(dir / "mesh_000transform_4_001.txt", someTransforms(3));
  const std::string msg =
      errorMessage([&] { readTrackerTransforms(dir / "mesh_000transform_4_001.txt"); });
  EXPECT_THAT(msg, HasSubstr("mesh_000transform_4_001.txt"));
  EXPECT_THAT(msg, HasSubstr("3 transforms, expected 4"));
}

TEST(FormatsTrackerTransforms, NotAMultipleOfTwelve) {
  const std::string msg = errorMessage([&] { parseTrackerTransforms("1 2 3 4 5", "t.txt"); });
  EXPECT_THAT(msg, HasSubstr("t.txt"));
  EXPECT_THAT(msg, HasSubstr("5 numbers, expected a multiple of 12"));
}

TEST(FormatsTrackerTransforms, MalformedNumberNamesTheLine) {
  const std::string msg = errorMessage([&] { parseTrackerTransforms("1 0 0\n0 1 x\n", "t.txt"); });
  EXPECT_THAT(msg, HasSubstr("t.txt:2"));
  EXPECT_THAT(msg, HasSubstr("malformed number 'x'"));
}

TEST(FormatsTrackerTransforms, NanIsRejected) {
  const std::string msg =
      errorMessage([&] { parseTrackerTransforms("1 0 0\n0 nan 0\n", "t.txt"); });
  EXPECT_THAT(msg, HasSubstr("t.txt:2"));
  EXPECT_THAT(msg, HasSubstr("not finite"));
}

}  // namespace
}  // namespace tvm
