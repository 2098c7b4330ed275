// The table of names behind every enum written as text: lists read "a, b or c", an unknown
// name is an error naming what was expected, aliases read but are never written.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "pipeline/model/enum_names.h"

namespace tvm {
namespace {

using ::testing::HasSubstr;

enum class Colour { Red, Green, Blue, Unnamed };

constexpr EnumName<Colour> kColours[] = {
    {Colour::Red, "red"}, {Colour::Green, "green"}, {Colour::Blue, "blue"}};
constexpr EnumName<Colour> kOldColours[] = {{Colour::Red, "crimson"}};
constexpr EnumNames<Colour> kColourNames{"colour", kColours, kOldColours};

TEST(ModelEnumNames, WritesEachValuesOneNameAndReadsItBack) {
  EXPECT_EQ(kColourNames.name(Colour::Green), "green");
  EXPECT_EQ(kColourNames.parse("blue"), Colour::Blue);
  EXPECT_EQ(kColourNames.find("red"), Colour::Red);
  EXPECT_FALSE(kColourNames.find("Red").has_value()) << "names are matched exactly";
  EXPECT_EQ(kColourNames.name(Colour::Unnamed), "") << "a value the table does not list";
}

TEST(ModelEnumNames, ReadsAliasesButNeverWritesThem) {
  EXPECT_EQ(kColourNames.parse("crimson"), Colour::Red);
  EXPECT_EQ(kColourNames.name(kColourNames.parse("crimson")), "red");
  EXPECT_EQ(kColourNames.expected(), "red, green or blue");
}

TEST(ModelEnumNames, ListsTheExpectedNames) {
  constexpr EnumNames<Colour> one{"colour", std::span(kColours, 1), {}};
  constexpr EnumNames<Colour> two{"colour", std::span(kColours, 2), {}};
  EXPECT_EQ(one.expected(), "red");
  EXPECT_EQ(two.expected(), "red or green");
}

TEST(ModelEnumNames, AnUnknownNameIsAnErrorNamingWhatWasExpected) {
  try {
    kColourNames.parse("mauve");
    FAIL() << "an unknown name was accepted";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "unknown colour 'mauve' (expected red, green or blue)");
  }
  EXPECT_THROW(kColourNames.parse(""), Error);
}

}  // namespace
}  // namespace tvm
