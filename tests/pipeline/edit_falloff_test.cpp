// Falloff values against their closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "enum_names_checks.h"
#include "pipeline/edit/falloff.h"
#include "pipeline/model/error.h"

namespace tvm {
namespace {

TEST(EditFalloff, GaussianRadiusIsWhereTheWeightIsOnePercent) {
  const Falloff f = Falloff::gaussianRadius(0.4);
  EXPECT_FLOAT_EQ(f.weight(0.0f), 1.0f);
  EXPECT_NEAR(f.weight(0.4f), 0.01f, 1e-7f);
  EXPECT_NEAR(f.weight(0.2f), std::pow(0.01, 0.25), 1e-6);  // exp(−σ r²/4) = 0.01^(1/4)
  EXPECT_NEAR(f.sigma(), -std::log(0.01) / 0.16, 1e-9);
}

TEST(EditFalloff, GaussianSigmaIsThePublishedControl) {
  const double sigma = 3.5;
  const Falloff f = Falloff::gaussianSigma(sigma);
  for (float d : {0.0f, 0.1f, 0.5f, 1.0f, 2.0f})
    EXPECT_NEAR(f.weight(d), std::exp(-sigma * d * d), 1e-6) << d;
}

TEST(EditFalloff, WendlandMatchesItsPolynomialAndIsCompact) {
  const Falloff f = Falloff::wendland(2.0);
  for (double r : {0.0, 0.1, 0.25, 0.5, 0.9, 0.999}) {
    const double closed = std::pow(1 - r, 4) * (4 * r + 1);
    EXPECT_NEAR(f.weight(static_cast<float>(2 * r)), closed, 1e-6) << r;
  }
  EXPECT_EQ(f.weight(2.0f), 0.0f);
  EXPECT_EQ(f.weight(5.0f), 0.0f);
  // C2 at the support: the value and the slope vanish there.
  EXPECT_LT(f.weight(1.998f), 1e-9f);
}

TEST(EditFalloff, HardAndConstant) {
  const Falloff hard = Falloff::hard(0.5);
  EXPECT_EQ(hard.weight(0.5f), 1.0f);
  EXPECT_EQ(hard.weight(0.5001f), 0.0f);
  EXPECT_EQ(Falloff::constant().weight(1e6f), 1.0f);
}

TEST(EditFalloff, NeverNegativeOrNan) {
  for (const Falloff& f : {Falloff::gaussianRadius(0.0), Falloff::gaussianRadius(1e-20),
                           Falloff::wendland(0.0), Falloff::hard(0.0)}) {
    for (float d : {0.0f, 1e-30f, 1.0f, 1e30f}) {
      const float w = f.weight(d);
      EXPECT_FALSE(std::isnan(w));
      EXPECT_GE(w, 0.0f);
      EXPECT_LE(w, 1.0f);
    }
  }
}

TEST(EditFalloff, NamesRoundTrip) {
  for (FalloffShape s :
       {FalloffShape::Gaussian, FalloffShape::Wendland, FalloffShape::Hard, FalloffShape::Constant})
    EXPECT_EQ(falloffShapeFromString(toString(s)), s);
  EXPECT_THROW(falloffShapeFromString("box"), Error);
  test::expectEnumNames(falloffShapeNames(), "falloff",
                        {{FalloffShape::Gaussian, "gaussian"},
                         {FalloffShape::Wendland, "wendland"},
                         {FalloffShape::Hard, "hard"},
                         {FalloffShape::Constant, "constant"}});
}

}  // namespace
}  // namespace tvm
