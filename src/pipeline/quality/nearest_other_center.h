#pragma once
// Every center's distance to its nearest other center, exactly, from a bucket grid of about
// one center per occupied bucket: an upper bound first (a hint, else the nearest buckets),
// then the buckets within it — per frame of the metrics table, where a k-d tree's build and
// queries cost several times more.
#include <span>
#include <vector>

#include "pipeline/model/geometry.h"

namespace tvm {

// d[i] = min over j ≠ i of ‖c_i − c_j‖ (float squared distances, as the k-d tree gives them,
// then the square root); empty for fewer than two centers. hint[i], when given, is a center
// likely near center i (e.g. its nearest in frame 0): its distance bounds the search, which
// stays exact whatever the hint is.
std::vector<float> nearestOtherDistances(const Points& centers, std::span<const int> hint = {});

}  // namespace tvm
