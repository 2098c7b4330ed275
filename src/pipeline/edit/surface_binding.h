#pragma once
// The surface binding of one frame: for every vertex, the original centers it follows and
// their normalised weights, computed once against the frame's ORIGINAL centers. Vertices are
// then a function of the current center state (surface_deformer.h), and an inverse index
// (center → bound vertices) makes an edit touch only the vertices of moved centers.
#include <cstdint>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "pipeline/edit/center_grid.h"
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

// Binds single vertices to one frame's original centers: a grid over the centers (and their
// local spacing for the automatic k), built once, then one exact k-nearest query per vertex.
// A vertex's entries depend only on its position, never on which vertices were bound before,
// so binding a frame in parts gives the same result as binding it whole.
class VertexBinder {
 public:
  // The previous query's neighbours, which bound the next query's search when vertices are
  // bound in spatially coherent order (one per thread; the answer never depends on it).
  struct Hint {
    int32_t ids[65];
    int count = 0;
  };

  // Throws Error for zero centers. Keeps a copy of what it needs, not a reference.
  VertexBinder(const Points& centers, const BindingSettings& settings);

  const BindingSettings& settings() const { return settings_; }
  const CenterGrid& grid() const { return grid_; }
  // The most entries a vertex can get (the size `centers` and `weights` must have).
  int maxEntries() const;
  // Vertex p's centers and normalised weights, largest weight first, zeros dropped. Returns
  // the count (≥ 1). Thread-safe.
  int bind(const float* p, int32_t* centers, float* weights, Hint* hint = nullptr) const;
  // How many nearest centers bind() looks at: k, or k + 1 when the next one is the cut-off.
  int wanted() const;
  // bind()'s entries from a vertex's wanted() nearest centers (`found` of them, by squared
  // distance then index, as CenterGrid::nearest gives them), for callers with their own
  // exact search (TileNearest). Returns the count (≥ 1).
  int weigh(const int32_t* ids, const float* squaredDistances, int found, int32_t* centers,
            float* weights) const;
  size_t memoryBytes() const { return grid_.memoryBytes() + spacing_.size() * 4; }

 private:
  BindingSettings settings_;
  CenterGrid grid_;
  std::vector<float> spacing_;  // automatic k: each center's distance to its nearest other
};

// Binds `vertices` (#V × 3) to `centers` (#K × 3, K ≥ 1), in parallel; the result does not
// depend on the thread count.
SurfaceBinding bindSurface(const Points& vertices, const Points& centers,
                           const BindingSettings& settings);

std::string_view toString(BindingWeights weights);
// Throws Error for an unknown name.
BindingWeights bindingWeightsFromString(std::string_view name);

}  // namespace tvm
