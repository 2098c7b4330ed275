#pragma once
// How rigidly each center's neighbourhood moves (SPEC §3, "Kabsch RMSD of neighborhoods"):
// the residual of the best rigid fit of a center's frame-0 nearest neighbours from one frame
// to the next. A rigid body scores 0 everywhere; a center that drifts against its
// neighbours, or a neighbourhood torn apart, raises it.
#include <vector>

#include "pipeline/model/geometry.h"

namespace tvm {

// Each center's `k` nearest centers in `first` (itself included, nearest first).
std::vector<std::vector<int>> nearestNeighbourhoods(const Points& first, int k);

// RMSD_i = sqrt(mean_j ‖R c_j^{from} + t − c_j^{to}‖²) over center i's neighbourhood, (R, t)
// the unweighted Kabsch fit of those rows; one value per center.
std::vector<double> kabschRmsd(const Points& from, const Points& to,
                               const std::vector<std::vector<int>>& neighbourhoods);

}  // namespace tvm
