// Time windows against their closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "enum_names_checks.h"
#include "pipeline/edit/time_window.h"

namespace tvm {
namespace {

TEST(EditTimeWindow, ClosedForms) {
  const TimeWindow all;
  EXPECT_EQ(all.weight(100, 3), 1.0);
  const TimeWindow gauss{WindowShape::Gaussian, 10};
  EXPECT_EQ(gauss.weight(5, 5), 1.0);
  EXPECT_NEAR(gauss.weight(15, 5), 0.01, 1e-12);
  EXPECT_NEAR(gauss.weight(0, 5), std::pow(0.01, 0.25), 1e-12);
  const TimeWindow linear{WindowShape::Linear, 4};
  EXPECT_DOUBLE_EQ(linear.weight(7, 5), 0.5);
  EXPECT_EQ(linear.weight(9, 5), 0.0);
  const TimeWindow bump{WindowShape::SmoothBump, 4};
  EXPECT_NEAR(bump.weight(7, 5), std::exp(1 - 1 / (1 - 0.25)), 1e-12);
  EXPECT_EQ(bump.weight(9, 5), 0.0);
}

TEST(EditTimeWindow, NeverNegativeInfiniteOrNan) {
  for (WindowShape s : {WindowShape::Gaussian, WindowShape::Linear, WindowShape::SmoothBump})
    for (double h : {0.0, -1.0, 1e-300, 0.5, 3.0, 1e300})
      for (int f = 0; f < 20; ++f) {
        const double w = TimeWindow{s, h}.weight(f, 7);
        EXPECT_TRUE(std::isfinite(w));
        EXPECT_GE(w, 0.0);
        EXPECT_LE(w, 1.0);
        if (f == 7) {
          EXPECT_EQ(w, 1.0);
        }
      }
}

TEST(EditTimeWindow, OneNamePerShape) {
  test::expectEnumNames(windowShapeNames(), "time window",
                        {{WindowShape::All, "all"},
                         {WindowShape::Gaussian, "gaussian"},
                         {WindowShape::Linear, "linear"},
                         {WindowShape::SmoothBump, "smooth-bump"}});
}
}  // namespace
}  // namespace tvm
