#pragma once
// The metrics table measured the straightforward way, one frame after another: every voxel's
// nearest center from the k-d tree (assignToNearest), every neighbourhood's Kabsch fit by SVD
// (kabschRmsd), nearest centers by brute force, the PCA from a full eigendecomposition. The
// reference measureCenterMetrics is tested and benchmarked against.
#include <vector>

#include "pipeline/quality/center_metrics.h"

namespace tvm {

CenterMetricsTable measureCenterMetricsBaseline(const std::vector<Points>& centers,
                                                const std::vector<VoxelGrid>& grids,
                                                const CenterMetricsOptions& options = {});

}  // namespace tvm
