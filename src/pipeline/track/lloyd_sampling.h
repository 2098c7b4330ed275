#pragma once
// Uniform sampling of the first frame (SPEC §1 step 2): K seeded random inside voxels, then
// Lloyd iterations (every voxel to its nearest center, every center to its cell's centroid),
// over-relaxed as the reference does.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "pipeline/model/enum_names.h"
#include "pipeline/model/geometry.h"
#include "pipeline/model/progress.h"
#include "pipeline/track/voxel_cells.h"

namespace tvm {

enum class LloydMethod {
  Plain,  // every step on the full voxel set (tracking.json files without a method)
  // The same steps on 4× and 2× coarser sets (coarse_voxels.h) first, then full-approximation
  // cycles between the finest coarse set and the full one, then the full set to the tolerance.
  Multilevel
};

struct LloydOptions {
  // Multilevel ends with a lower DFU than Plain on gears (0.0745 against 0.0789 at 256/1000,
  // seeds 1–4; 0.0670 against 0.0678 at 512/2000) and bcn, on its cells' centroids (E_U
  // ~1e-8 voxel² against ~1e-6), in 1.0–1.5× less CPU; see the README's note on the sampler.
  LloydMethod method = LloydMethod::Multilevel;
  int centers = 1000;
  uint64_t seed = 1;
  // The reference runs 100 steps. That leaves the slow (long-wavelength) modes of the
  // centroidal tessellation unconverged, and tracking then finishes the relaxation over the
  // next frames as drift: on the rotating pent, centers slide off the true rotation by 1.5
  // voxels RMS within 25 frames after 100 steps, 0.8 after 1000.
  int iterations = 1000;        // per level
  double overRelaxation = 1.8;  // c ← c + ω (x̄ − c); the last step uses ω = 1
  // Stop early when no center moves more than this many voxel sizes (0: run all).
  double tolerance = 0.002;
};

struct LloydResult {
  Points centers;             // K × 3, each in an inside voxel
  std::vector<int32_t> cell;  // per voxel of the set, its center
  // Assignments of the full set's voxels, and of coarser sets' (Multilevel): Lloyd steps, and
  // the centroid evaluations of the full approximation cycles.
  int iterations = 0;
  int coarseIterations = 0;
  double lastMove = 0;          // largest move of a center in the last step, voxel sizes
  double uniformityEnergy = 0;  // E_U = ½ Σ ‖c_i − x̄_i‖² after the last step
};

// "plain", "multilevel".
const EnumNames<LloydMethod>& lloydMethodNames();
std::string_view toString(LloydMethod method);
LloydMethod lloydMethodFromString(std::string_view name);  // throws Error on another name

// Deterministic for a seed (and independent of the thread count). Throws Error when the set
// has fewer inside voxels than K.
LloydResult lloydSample(const VoxelSet& voxels, const LloydOptions& options,
                        const Progress& progress = {});

}  // namespace tvm
