#include "pipeline/edit/falloff.h"

#include <cmath>
#include <string>

#include "pipeline/model/error.h"

namespace tvm {

Falloff Falloff::gaussianSigma(double sigma) {
  return {FalloffShape::Gaussian, std::sqrt(kGaussianRadiusFactor / sigma)};
}

double Falloff::sigma() const {
  return kGaussianRadiusFactor / (radius * radius);
}

float Falloff::weightSquared(float distanceSquared) const {
  // At the brush center every shape is 1 (also for degenerate radii, where σ · 0 = ∞ · 0).
  if (distanceSquared == 0) return 1.0f;
  switch (shape) {
    case FalloffShape::Gaussian:
      // A zero radius means a brush of one point; avoid 0 · ∞.
      if (radius <= 0) return 0.0f;
      return std::exp(-static_cast<float>(sigma()) * distanceSquared);
    case FalloffShape::Wendland: {
      if (radius <= 0) return 0.0f;
      const float r = std::sqrt(distanceSquared) / static_cast<float>(radius);
      if (r >= 1.0f) return 0.0f;
      const float a = 1.0f - r;
      return a * a * a * a * (4.0f * r + 1.0f);
    }
    case FalloffShape::Hard:
      return distanceSquared <= static_cast<float>(radius * radius) ? 1.0f : 0.0f;
    case FalloffShape::Constant:
      return 1.0f;
  }
  return 0.0f;
}

const EnumNames<FalloffShape>& falloffShapeNames() {
  static constexpr EnumName<FalloffShape> kNames[] = {{FalloffShape::Gaussian, "gaussian"},
                                                      {FalloffShape::Wendland, "wendland"},
                                                      {FalloffShape::Hard, "hard"},
                                                      {FalloffShape::Constant, "constant"}};
  static constexpr EnumNames<FalloffShape> kTable{"falloff", kNames, {}};
  return kTable;
}

std::string_view toString(FalloffShape shape) {
  return falloffShapeNames().name(shape);
}

FalloffShape falloffShapeFromString(std::string_view name) {
  return falloffShapeNames().parse(name);
}

}  // namespace tvm
