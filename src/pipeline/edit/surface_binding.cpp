#include "pipeline/edit/surface_binding.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <string>

#include "pipeline/model/error.h"

namespace tvm {
namespace {

constexpr int kMaxNeighbors = 64;

int slotCount(const BindingSettings& s) {
  return std::clamp(s.neighbors <= 0 ? s.autoMaximum : s.neighbors, 1, kMaxNeighbors);
}

}  // namespace

VertexBinder::VertexBinder(const Points& centers, const BindingSettings& settings)
    : settings_(settings),
      grid_(centers.rows() > 0 ? centers : throw Error("cannot bind a surface to zero centers")) {
  if (settings.neighbors > 0) return;
  // Each center's distance to its nearest other center: the local spacing.
  spacing_.assign(centers.rows(), 0.0f);
  tbb::parallel_for(tbb::blocked_range<int>(0, static_cast<int>(centers.rows()), 256),
                    [&](const tbb::blocked_range<int>& range) {
                      for (int c = range.begin(); c < range.end(); ++c) {
                        int32_t ids[2];
                        float d2[2];
                        const int n = grid_.nearest(centers.row(c).data(), 2, ids, d2);
                        spacing_[c] = n == 2 ? std::sqrt(d2[1]) : 0.0f;
                      }
                    });
}

int VertexBinder::maxEntries() const {
  return slotCount(settings_);
}

int VertexBinder::wanted() const {
  // Softmin and automatic need the next neighbour (or the reach) as the cut-off.
  const bool wantNext = settings_.neighbors <= 0 || settings_.weights == BindingWeights::Softmin;
  return slotCount(settings_) + (wantNext ? 1 : 0);
}

int VertexBinder::bind(const float* p, int32_t* out, float* outWeights, Hint* hint) const {
  std::array<int32_t, kMaxNeighbors + 1> ids;
  std::array<float, kMaxNeighbors + 1> d2;
  const int want = wanted();
  const int found = hint && hint->count >= want
                        ? grid_.nearest(p, want, ids.data(), d2.data(), std::span(hint->ids, want))
                        : grid_.nearest(p, want, ids.data(), d2.data());
  if (hint) {
    std::copy_n(ids.begin(), found, hint->ids);
    hint->count = found;
  }
  return weigh(ids.data(), d2.data(), found, out, outWeights);
}

int VertexBinder::weigh(const int32_t* ids, const float* d2, int found, int32_t* out,
                        float* outWeights) const {
  const BindingSettings& s = settings_;
  const bool automatic = s.neighbors <= 0;
  const int k = slotCount(s);
  std::array<float, kMaxNeighbors + 1> d{};
  for (int i = 0; i < found; ++i)
    d[i] = std::sqrt(d2[i]);

  int count = std::min(found, k);
  float cutoff = 0.0f;  // the distance where the weights reach 0
  if (automatic) {
    cutoff = d[0] + s.autoReach * spacing_[ids[0]];
    while (count > 1 && d[count - 1] >= cutoff)
      --count;
    if (found > count) cutoff = std::min(cutoff, d[count]);
  } else if (s.weights == BindingWeights::Softmin) {
    cutoff = found > k ? d[k] : -1.0f;  // no next neighbour: no shift
  } else {
    cutoff = d[count - 1];
  }

  std::array<double, kMaxNeighbors> w;
  double total = 0;
  if (s.weights == BindingWeights::Published) {
    for (int i = 0; i < count; ++i)
      w[i] = cutoff > 0 ? std::max(0.0, 1.0 - d[i] / cutoff) : 0;
  } else {
    // τ grows with d_1 as in the reference; the shift makes the neighbour at the cut-off 0,
    // so weights are continuous when the neighbour set changes.
    const double tau = s.softminShape * d[0] + 1e-12;
    const double shift = cutoff >= 0 ? std::exp(-cutoff / tau) : 0.0;
    for (int i = 0; i < count; ++i)
      w[i] = std::max(0.0, std::exp(-d[i] / tau) - shift);
  }
  for (int i = 0; i < count; ++i)
    total += w[i];
  if (!(total > 0)) {
    // All neighbours equally far (or k = 1): follow the nearest ones equally.
    int equal = 1;
    while (equal < count && d[equal] <= d[0])
      ++equal;
    for (int i = 0; i < count; ++i)
      w[i] = i < equal ? 1.0 : 0.0;
    total = equal;
  }
  int n = 0;
  // Nearest first already means largest weight first for both weightings.
  for (int i = 0; i < count; ++i)
    if (w[i] > 0) {
      out[n] = ids[i];
      outWeights[n++] = static_cast<float>(w[i] / total);
    }
  return n;
}

SurfaceBinding bindSurface(const Points& vertices, const Points& centers,
                           const BindingSettings& settings) {
  const VertexBinder binder(centers, settings);
  const int nv = static_cast<int>(vertices.rows());
  const int nk = static_cast<int>(centers.rows());

  // Pass 1: per-vertex entries into fixed-size slots, so threads never share state.
  const int slot = binder.maxEntries();
  std::vector<int32_t> slotCenters(static_cast<size_t>(nv) * slot);
  std::vector<float> slotWeights(static_cast<size_t>(nv) * slot);
  std::vector<int32_t> counts(nv);
  tbb::parallel_for(tbb::blocked_range<int>(0, nv, 512), [&](const tbb::blocked_range<int>& r) {
    VertexBinder::Hint hint;
    for (int v = r.begin(); v < r.end(); ++v) {
      const size_t at = static_cast<size_t>(v) * slot;
      counts[v] =
          binder.bind(vertices.row(v).data(), slotCenters.data() + at, slotWeights.data() + at);
    }
  });

  // Pass 2: compact (serial prefix sum, deterministic) and build the inverse index.
  SurfaceBinding b;
  b.offsets.resize(nv + 1);
  b.offsets[0] = 0;
  for (int v = 0; v < nv; ++v)
    b.offsets[v + 1] = b.offsets[v] + counts[v];
  b.centers.resize(b.offsets[nv]);
  b.weights.resize(b.offsets[nv]);
  b.vertexOffsets.assign(nk + 1, 0);
  for (int v = 0; v < nv; ++v) {
    const size_t at = static_cast<size_t>(v) * slot;
    for (int i = 0; i < counts[v]; ++i) {
      b.centers[b.offsets[v] + i] = slotCenters[at + i];
      b.weights[b.offsets[v] + i] = slotWeights[at + i];
      ++b.vertexOffsets[slotCenters[at + i] + 1];
    }
  }
  for (int c = 0; c < nk; ++c)
    b.vertexOffsets[c + 1] += b.vertexOffsets[c];
  b.vertices.resize(b.vertexOffsets[nk]);
  std::vector<int32_t> fill(b.vertexOffsets.begin(), b.vertexOffsets.end() - 1);
  for (int v = 0; v < nv; ++v)
    for (int32_t c : b.centersOf(v))
      b.vertices[fill[c]++] = v;
  return b;
}

std::string_view toString(BindingWeights weights) {
  return weights == BindingWeights::Published ? "published" : "softmin";
}

BindingWeights bindingWeightsFromString(std::string_view name) {
  if (name == "published") return BindingWeights::Published;
  if (name == "softmin") return BindingWeights::Softmin;
  throw Error("unknown surface weights '" + std::string(name) +
              "' (expected published or softmin)");
}

}  // namespace tvm
