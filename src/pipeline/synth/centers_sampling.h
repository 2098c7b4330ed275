#pragma once
// Perfectly tracked centers for a generated sample: K centers spread uniformly through the
// body's rest volume (seeded random inside voxels, then Lloyd iterations over the inside
// voxels, as the tracker's first frame does), carried to every frame by the ground truth.
// With a prop the volume is body and prop together (apart at rest), so the prop gets its
// share of the centers by volume, as a tracker sampling the first frame uniformly would give
// it; a center inside the prop then follows the prop's rigid motion.
#include <cstdint>
#include <vector>

#include "pipeline/model/geometry.h"
#include "pipeline/synth/ground_truth.h"

namespace tvm::synth {

struct CenterSampling {
  int count = 1000;
  uint64_t seed = 1;
  int maxIterations = 40;
  // Stop when no center moves farther than this fraction of the voxel size.
  float tolerance = 0.02f;
};

// K × 3 rest-space centers, each inside the scene at rest and, carried by the ground truth,
// in every frame of `truth`. Deterministic for a seed.
Points sampleRestCenters(const GroundTruth& truth, const CenterSampling& options);

// The rest centers carried to every frame of `truth` (one K × 3 matrix per frame).
std::vector<Points> trackCenters(const GroundTruth& truth, const Points& restCenters);

}  // namespace tvm::synth
