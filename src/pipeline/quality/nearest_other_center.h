#pragma once
// Every center's distance to its nearest other center, exactly, from a bucket grid of about
// one center per bucket searched ring by ring — per frame of the metrics table, where a k-d
// tree's build and queries cost ~10× more.
#include <vector>

#include "pipeline/model/geometry.h"

namespace tvm {

// d[i] = min over j ≠ i of ‖c_i − c_j‖ (float squared distances, as the k-d tree gives them,
// then the square root); empty for fewer than two centers.
std::vector<float> nearestOtherDistances(const Points& centers);

}  // namespace tvm
