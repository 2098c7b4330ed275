#pragma once
// The surface binding of one frame: for every vertex, the original centers it follows and
// their normalised weights, computed once against the frame's ORIGINAL centers. Vertices are
// then a function of the current center state (surface_deformer.h), and an inverse index
// (center → bound vertices) makes an edit touch only the vertices of moved centers.
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "pipeline/model/geometry.h"

namespace tvm {

enum class BindingWeights {
  Published,  // w_i = 1 − d_i/d_k over the k nearest, normalised (SPEC §2.4)
  Softmin     // exp(−d_i/τ) shifted to 0 at the cut-off, τ = shape · d_1 (2024 reference)
};

struct BindingSettings {
  BindingWeights weights = BindingWeights::Published;
  // Surface neighbours k. 0: automatic, every center within d_1 + autoReach · s of the
  // vertex (s: the nearest center's distance to its own nearest center, the local spacing),
  // at most autoMaximum, with the weights cut off at that reach.
  int neighbors = 8;
  float softminShape = 2.0f;
  float autoReach = 0.75f;
  int autoMaximum = 32;
};

struct SurfaceBinding {
  // Vertex v is bound to centers[offsets[v] .. offsets[v+1]) with the same-index weights,
  // the largest weight first; zero weights are left out. Weights sum to 1 (up to rounding).
  std::vector<int32_t> offsets;  // #V + 1
  std::vector<int32_t> centers;
  std::vector<float> weights;
  // Center c has bound vertices[vertexOffsets[c] .. vertexOffsets[c+1]), ascending.
  std::vector<int32_t> vertexOffsets;  // #K + 1
  std::vector<int32_t> vertices;

  int vertexCount() const { return offsets.empty() ? 0 : static_cast<int>(offsets.size()) - 1; }
  std::span<const int32_t> centersOf(int v) const {
    return {centers.data() + offsets[v], static_cast<size_t>(offsets[v + 1] - offsets[v])};
  }
  std::span<const float> weightsOf(int v) const {
    return {weights.data() + offsets[v], static_cast<size_t>(offsets[v + 1] - offsets[v])};
  }
  std::span<const int32_t> verticesOf(int center) const {
    return {vertices.data() + vertexOffsets[center],
            static_cast<size_t>(vertexOffsets[center + 1] - vertexOffsets[center])};
  }
  size_t memoryBytes() const {
    return 4 * (offsets.size() + centers.size() + weights.size() + vertexOffsets.size() +
                vertices.size());
  }
};

// Binds `vertices` (#V × 3) to `centers` (#K × 3, K ≥ 1), in parallel; the result does not
// depend on the thread count.
SurfaceBinding bindSurface(const Points& vertices, const Points& centers,
                           const BindingSettings& settings);

std::string_view toString(BindingWeights weights);
// Throws Error for an unknown name.
BindingWeights bindingWeightsFromString(std::string_view name);

}  // namespace tvm
