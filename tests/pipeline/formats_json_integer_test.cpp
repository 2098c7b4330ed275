// Integers read from JSON files (formats/json_integer.h): only integral values in range.
#include "pipeline/formats/json_integer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "formats_test_helpers.h"

namespace tvm {
namespace {

using nlohmann::json;
using test::errorMessage;
using ::testing::HasSubstr;

TEST(FormatsJsonInteger, IntegralValuesInRange) {
  EXPECT_EQ(jsonInteger<int>(json(42), "k"), 42);
  EXPECT_EQ(jsonInteger<int>(json(-7), "k"), -7);
  EXPECT_EQ(jsonInteger<int>(json::parse("3.0"), "k"), 3);
  EXPECT_EQ(jsonInteger<uint64_t>(json::parse("18446744073709551615"), "seed"),
            std::numeric_limits<uint64_t>::max());
  EXPECT_EQ(jsonInteger<int32_t>(json(2147483647), "k"), 2147483647);
  EXPECT_EQ(jsonInteger<int32_t>(json::parse("-2147483648"), "k"), -2147483647 - 1);
  EXPECT_EQ(jsonInteger<int>(json(5), "grid", 1, 10), 5);
}

// nlohmann's get<int>() turned 1e30 into undefined behaviour (seen with fuzz_edit_log under
// UBSan) and 4294967296 into 0, a valid center.
TEST(FormatsJsonInteger, AnythingElseIsAnErrorNamingTheKeyAndRange) {
  const auto message = [](const char* text) {
    return errorMessage([&] { jsonInteger<int32_t>(json::parse(text), "center"); });
  };
  EXPECT_THAT(message("1e30"),
              HasSubstr("center: expected an integer in [-2147483648, 2147483647], got 1e+30"));
  EXPECT_THAT(message("4294967296"), HasSubstr("got 4294967296"));
  EXPECT_THAT(message("-2147483649"), HasSubstr("got -2147483649"));
  EXPECT_THAT(message("2147483648.0"), HasSubstr("expected an integer"));
  EXPECT_THAT(message("0.5"), HasSubstr("got 0.5"));
  EXPECT_THAT(message("\"3\""), HasSubstr("got \"3\""));
  EXPECT_THAT(message("null"), HasSubstr("got null"));
  EXPECT_THAT(errorMessage([&] { jsonInteger<uint64_t>(json(-1), "seed"); }), HasSubstr("seed"));
  EXPECT_THAT(
      errorMessage([&] { jsonInteger<uint64_t>(json::parse("1.8446744073709552e19"), "s"); }),
      HasSubstr("expected an integer"));  // 2^64 as a double
  EXPECT_THAT(errorMessage([&] { jsonInteger<int>(json(0), "grid", 1, 4096); }),
              HasSubstr("grid: expected an integer in [1, 4096], got 0"));
}

TEST(FormatsJsonInteger, ArraysAndOptionalKeys) {
  EXPECT_EQ(jsonIntegers<int32_t>(json::parse("[1, 2.0, 3]"), "locked"),
            (std::vector<int32_t>{1, 2, 3}));
  EXPECT_THAT(errorMessage([&] { jsonIntegers<int32_t>(json::parse("[1, 1e30]"), "locked"); }),
              HasSubstr("locked"));
  EXPECT_THAT(errorMessage([&] { jsonIntegers<int32_t>(json(3), "locked"); }),
              HasSubstr("locked: expected an array"));
  EXPECT_EQ(jsonIntegerOr<int>(json::parse("{}"), "version", 7), 7);
  EXPECT_EQ(jsonIntegerOr<int>(json::parse(R"({"version": 1})"), "version", 7), 1);
  EXPECT_THAT(errorMessage([&] { jsonIntegerOr<int>(json::parse("[]"), "version", 7); }),
              HasSubstr("version"));
}

}  // namespace
}  // namespace tvm
