#include "pipeline/formats/natural_order.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace tvm {
namespace {

using ::testing::ElementsAre;

TEST(FormatsNaturalOrder, NumbersCompareByValue) {
  std::vector<std::string> names = {"mesh_10.obj", "mesh_2.obj", "mesh_1.obj", "mesh_100.obj"};
  sortByLastNumber(names);
  EXPECT_THAT(names, ElementsAre("mesh_1.obj", "mesh_2.obj", "mesh_10.obj", "mesh_100.obj"));
}

TEST(FormatsNaturalOrder, LastNumberDecides) {
  // The reference tracker's names carry the frame index last, after K and a mesh number.
  std::vector<std::string> names = {"mesh_000res_1000_10.bin", "mesh_000res_1000_9.bin",
                                    "mesh_000res_1000_000.bin", "a_99_1.bin"};
  sortByLastNumber(names);
  EXPECT_THAT(names, ElementsAre("mesh_000res_1000_000.bin", "a_99_1.bin", "mesh_000res_1000_9.bin",
                                 "mesh_000res_1000_10.bin"));
}

TEST(FormatsNaturalOrder, LeadingZerosAndTies) {
  std::vector<std::string> names = {"b_0002.obj", "a_2.obj", "a_02.obj", "mesh_0001.obj"};
  sortByLastNumber(names);
  // 1 first; then the three spellings of 2, broken by the whole name naturally.
  EXPECT_THAT(names, ElementsAre("mesh_0001.obj", "a_2.obj", "a_02.obj", "b_0002.obj"));
}

TEST(FormatsNaturalOrder, NamesWithoutNumbersComeFirst) {
  std::vector<std::string> names = {"x1.obj", "beta.obj", "alpha.obj"};
  sortByLastNumber(names);
  EXPECT_THAT(names, ElementsAre("alpha.obj", "beta.obj", "x1.obj"));
}

TEST(FormatsNaturalOrder, ExtensionDigitsAreIgnored) {
  std::vector<std::string> names = {"f_3.mp4", "f_2.mp4"};
  sortByLastNumber(names);
  EXPECT_THAT(names, ElementsAre("f_2.mp4", "f_3.mp4"));
}

TEST(FormatsNaturalOrder, HugeNumbersDoNotOverflow) {
  EXPECT_TRUE(lastNumberLess("f_99999999999999999999998.obj", "f_99999999999999999999999.obj"));
  EXPECT_FALSE(lastNumberLess("f_99999999999999999999999.obj", "f_99999999999999999999998.obj"));
}

TEST(FormatsNaturalOrder, NaturalLessIsAStrictOrder) {
  EXPECT_TRUE(naturalLess("a2b", "a10b"));
  EXPECT_FALSE(naturalLess("a10b", "a2b"));
  EXPECT_FALSE(naturalLess("same", "same"));
  EXPECT_TRUE(naturalLess("abc", "abcd"));
}

}  // namespace
}  // namespace tvm
