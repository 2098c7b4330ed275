#include "pipeline/track/tracking_settings.h"

namespace tvm {

nlohmann::json toJson(const TrackingSettings& s) {
  return {
      {"voxelization",
       {{"grid", s.voxelizer.resolution},
        {"sequence_voxel_size", s.voxelizer.sequenceVoxelSize},
        {"inside_test", insideTestName(s.voxelizer.insideTest)},
        {"winding_beta", s.voxelizer.beta}}},
      {"sampling",
       {{"centers", s.sampling.centers},
        {"seed", s.sampling.seed},
        {"iterations", s.sampling.iterations},
        {"over_relaxation", s.sampling.overRelaxation},
        {"tolerance", s.sampling.tolerance}}},
      {"tracking",
       {{"beta", s.beta},
        {"over_relaxation", s.overRelaxation},
        {"max_iterations", s.maxIterations},
        {"convergence", s.convergence},
        {"mu", s.mu},
        {"proximity_falloff", s.proximityFalloff},
        {"motion_falloff", s.motionFalloff},
        {"alpha", s.alpha},
        {"filter", s.filter == AffinityFilter::Iir ? "iir" : "min"}}},
  };
}

}  // namespace tvm
