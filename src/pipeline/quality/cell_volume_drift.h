#pragma once
// Cell-volume drift over time: whether a center keeps the same share of the volume. Shares,
// not voxel counts, so a body that grows or a scan that loses volume as a whole does not
// count as drift; a center sliding into a thin part, or being squeezed by its neighbours,
// does.
#include <cstdint>
#include <vector>

namespace tvm {

// drift[f][i] = (n_i^f / N^f) / (n_i^0 / N^0) − 1, n_i^f the voxels of center i's cell in
// frame f and N^f all of frame f's voxels (counts[f][i] = n_i^f). A center with an empty
// frame-0 cell has no reference share: 0 there. Frame 0 is 0 by definition.
std::vector<std::vector<double>> cellVolumeDrift(const std::vector<std::vector<int64_t>>& counts);

}  // namespace tvm
