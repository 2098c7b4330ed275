#pragma once
// Where PCA compactness's residual lies (trajectory_metrics.h): each center's distance, per
// frame, from its trajectory rebuilt from the trajectories' first principal components. The
// trajectory of center i is row i of the K × 3F matrix X of every frame's centers, column
// means removed; X̂ is its best rank-m approximation, and residual(f, i) = ‖X_i,f − X̂_i,f‖.
// Σ residual² / ‖X‖² · 100 is pcaCompactness(frames, m).
#include <vector>

#include "pipeline/model/geometry.h"

namespace tvm {

struct PcaResidual {
  std::vector<float> distance;  // F × K, frame-major: distance[f · K + i]
  double energy = 0;            // ‖X‖²
  double residualEnergy = 0;    // ‖X − X̂‖²
  double percent() const { return energy > 0 ? 100.0 * residualEnergy / energy : 0.0; }
};

// The principal directions come from the smaller Gram matrix (XᵀX or XXᵀ) by subspace
// iteration with Rayleigh–Ritz, checked to converge (eigen-residuals ≤ 1e-10 of the largest
// eigenvalue), else from a full eigendecomposition. Throws Error when frames differ in K.
PcaResidual pcaResidual(const std::vector<Points>& frames, int components);

// The same from a full eigendecomposition only: the straightforward reference.
PcaResidual pcaResidualByFullEigensolver(const std::vector<Points>& frames, int components);

}  // namespace tvm
