#pragma once
// Falloff shapes of a brush: weight in [0, 1] as a function of the distance from the brush
// center. Every shape is 1 at distance 0 and never negative.
#include <string_view>

#include "pipeline/model/enum_names.h"

namespace tvm {

enum class FalloffShape {
  Gaussian,  // exp(−σ d²), σ = −ln(0.01)/r²: 0.01 at the radius (the published control)
  Wendland,  // C2, compact: (1 − d/r)⁴ (4 d/r + 1) for d < r, else 0
  Hard,      // 1 for d ≤ r, else 0 (a threshold)
  Constant   // 1 everywhere
};

struct Falloff {
  FalloffShape shape = FalloffShape::Gaussian;
  // Gaussian: where the weight is 0.01; Wendland: the support; Hard: the threshold.
  double radius = 1.0;

  static Falloff gaussianRadius(double r) { return {FalloffShape::Gaussian, r}; }
  // The published σ control: w = exp(−σ d²).
  static Falloff gaussianSigma(double sigma);
  static Falloff wendland(double support) { return {FalloffShape::Wendland, support}; }
  static Falloff hard(double threshold) { return {FalloffShape::Hard, threshold}; }
  static Falloff constant() { return {FalloffShape::Constant, 0.0}; }

  // σ of the Gaussian with this radius.
  double sigma() const;
  // Weight at squared distance d² (squared, so callers avoid a square root).
  float weightSquared(float distanceSquared) const;
  float weight(float distance) const { return weightSquared(distance * distance); }
};

// −ln(0.01): the Gaussian's σ · r² when the weight at r is 0.01.
inline constexpr double kGaussianRadiusFactor = 4.605170185988091;

const EnumNames<FalloffShape>& falloffShapeNames();
std::string_view toString(FalloffShape shape);
// Throws Error for an unknown name.
FalloffShape falloffShapeFromString(std::string_view name);

}  // namespace tvm
