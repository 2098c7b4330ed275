#pragma once
// Measures the per-center, per-frame metrics table (center_metrics_table.h) of tracked
// centers on given voxel grids, in parallel over frames: cells by nearestCenterCounts, the
// neighbourhoods' Kabsch RMSD by fastKabschRmsd, the PCA residual by pcaResidual. With the
// grids cached, 250 frames × 4000 centers at grid 256 take about a second on two cores
// (bench/bench_center_metrics.cpp against the straightforward per-frame baseline,
// center_metrics_baseline.h, which gives the same table).
#include <vector>

#include "pipeline/model/geometry.h"
#include "pipeline/model/progress.h"
#include "pipeline/quality/center_metrics_table.h"
#include "pipeline/track/voxel_grid.h"

namespace tvm {

struct CenterMetricsOptions {
  int pcaComponents = 10;       // the PCA residual's components (tracking_quality's default)
  int rigidityNeighbours = 10;  // the Kabsch RMSD's neighbourhood, the center included
  // Where center i should be in frame f (truth[f] is K × 3), e.g. frame 0's centers carried by
  // a generated sample's skeleton, or true centers: adds GroundTruthError.
  const std::vector<Points>* truth = nullptr;
};

// centers[f] is frame f's K × 3 centers, grids[f] its voxels. Throws Error when the counts of
// frames, grids, truth frames or centers per frame differ, or there are no centers. Throws
// Cancelled when `progress` returns false (it is called on the calling thread only).
CenterMetricsTable measureCenterMetrics(const std::vector<Points>& centers,
                                        const std::vector<VoxelGrid>& grids,
                                        const CenterMetricsOptions& options = {},
                                        const Progress& progress = {});

namespace detail {
// The checks both measurements make (center_metrics_baseline.h too).
void checkCenterMetricsInputs(const std::vector<Points>& centers,
                              const std::vector<VoxelGrid>& grids,
                              const CenterMetricsOptions& options);
// Uniformity and cell-volume drift of every frame, from the table's cell voxels.
void setCellMetrics(CenterMetricsTable& table);
}  // namespace detail

}  // namespace tvm
