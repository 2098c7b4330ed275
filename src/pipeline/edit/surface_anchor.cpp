#include "pipeline/edit/surface_anchor.h"

#include <algorithm>
#include <numeric>

namespace tvm {

AnchorBinding bindAnchor(const Points& centers, const Eigen::Vector3f& point,
                         const BindingSettings& settings) {
  const VertexBinder binder(centers, settings);
  AnchorBinding b;
  b.centers.resize(binder.maxEntries());
  b.weights.resize(binder.maxEntries());
  const int n = binder.bind(point.data(), b.centers.data(), b.weights.data());
  b.centers.resize(n);
  b.weights.resize(n);
  return b;
}

AnchorGain anchorGain(const AnchorBinding& binding, std::span<const float> weights) {
  // Entries with a positive brush weight, by where they saturate (g = 1 / b).
  std::vector<std::pair<double, double>> entries;  // (b, w̄)
  for (size_t i = 0; i < binding.centers.size(); ++i) {
    const double b = weights[binding.centers[i]];
    if (b > 0) entries.emplace_back(b, binding.weights[i]);
  }
  if (entries.empty()) return {1.0f, 0.0f};
  std::sort(entries.begin(), entries.end(),
            [](const auto& x, const auto& y) { return x.first > y.first; });
  // f(g) = saturated + g · slope between breakpoints.
  double saturated = 0;
  double slope = 0;
  for (const auto& [b, w] : entries)
    slope += w * b;
  for (size_t i = 0; i < entries.size(); ++i) {
    const double next = 1.0 / entries[i].first;
    if (slope > 0) {
      const double g = (1.0 - saturated) / slope;
      if (g <= next) return {static_cast<float>(g), 1.0f};
    }
    saturated += entries[i].second;
    slope -= entries[i].second * entries[i].first;
  }
  // Every entry saturated short of 1: the largest gain that still changes anything.
  return {static_cast<float>(1.0 / entries.back().first), static_cast<float>(saturated)};
}

}  // namespace tvm
