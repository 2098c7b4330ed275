// The shared scanners of the text readers (formats/text_scan.h) at their edges.
#include "pipeline/formats/text_scan.h"

#include <gtest/gtest.h>

#include <string_view>

namespace tvm {
namespace {

int64_t parsed(std::string_view text) {
  int64_t value = 0;
  const char* end = scan::parseInt(text.data(), text.data() + text.size(), value);
  EXPECT_EQ(end, text.data() + text.size()) << text;
  return value;
}

constexpr int64_t kCap = int64_t{1} << 62;

// Issue 17: 19 digits overflowed `value * 10` (signed: undefined behaviour) and came back
// negative, which a reader then took for a relative index or a negative count.
TEST(FormatsTextScan, LongIntegersClampInsteadOfOverflowing) {
  EXPECT_EQ(parsed("9999999999999999999"), kCap);
  EXPECT_EQ(parsed("-9999999999999999999"), -kCap);
  EXPECT_EQ(parsed("922337203685477580"), 922337203685477580);  // 18 digits: exact
  EXPECT_EQ(parsed("4611686018427387903"), kCap - 1);           // just below the cap
  EXPECT_EQ(parsed("4611686018427387904"), kCap);
  EXPECT_EQ(parsed("4611686018427387905"), kCap);
  EXPECT_EQ(parsed("+123456789012345678901234567890"), kCap);
  EXPECT_EQ(parsed("0000000000000000000000000000042"), 42);  // leading zeros are not digits of size
}

TEST(FormatsTextScan, PastBreakNeverPassesTheEnd) {
  const std::string_view text = "a\nb";
  const char* end = text.data() + text.size();
  const char* second = scan::pastBreak(scan::lineEnd(text.data(), end), end);
  EXPECT_EQ(second, text.data() + 2);
  EXPECT_EQ(scan::pastBreak(scan::lineEnd(second, end), end), end);  // no break after "b"
  EXPECT_EQ(scan::pastBreak(end, end), end);
}

}  // namespace
}  // namespace tvm
