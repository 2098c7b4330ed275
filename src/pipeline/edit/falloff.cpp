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

std::string_view toString(FalloffShape shape) {
  switch (shape) {
    case FalloffShape::Gaussian:
      return "gaussian";
    case FalloffShape::Wendland:
      return "wendland";
    case FalloffShape::Hard:
      return "hard";
    case FalloffShape::Constant:
      return "constant";
  }
  return "gaussian";
}

FalloffShape falloffShapeFromString(std::string_view name) {
  for (FalloffShape s :
       {FalloffShape::Gaussian, FalloffShape::Wendland, FalloffShape::Hard, FalloffShape::Constant})
    if (toString(s) == name) return s;
  throw Error("unknown falloff '" + std::string(name) +
              "' (expected gaussian, wendland, hard or constant)");
}

}  // namespace tvm
