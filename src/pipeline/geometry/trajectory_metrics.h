#pragma once
// Measures of the centers' trajectories over the whole sequence (issue #5 step 5): how few
// principal components describe them (PCA compactness) and how evenly they are spaced
// through time (irregularity). `frames[f]` is frame f's K × 3 centers, K the same in all.
#include <vector>

#include "pipeline/model/geometry.h"

namespace tvm {

// Percent of the trajectories' energy left after the best rank-`components` approximation:
// the trajectory of center i is the row (c_i^0, …, c_i^{F−1}) of a K × 3F matrix; its column
// means are removed (a common motion costs nothing) and 100 · Σ_{k>m} λ_k / Σ_k λ_k is
// returned, λ the eigenvalues of its covariance. A rigid motion has rank ≤ 3, so it scores 0
// with m ≥ 3; tracking jitter raises the score. Lower is better; 0 when there is no energy.
double pcaCompactness(const std::vector<Points>& frames, int components);

// For every center, the root mean square distance to its nearest other trajectory:
// d_i = sqrt(min_{j≠i} (1/F) Σ_f ‖c_i^f − c_j^f‖²). A center that clumps with another has a
// small d_i; an even sampling gives every center about the same d_i. Exact (brute force over
// pairs, in parallel). Empty for fewer than two centers.
std::vector<double> nearestTrajectoryDistances(const std::vector<Points>& frames);

// The index j ≠ i reaching d_i, per center (−1 for fewer than two centers).
std::vector<int> nearestTrajectories(const std::vector<Points>& frames);

// Irregularity of the sampling: standard deviation over mean of the d_i (population std);
// 0 for a perfectly even sampling. Lower is better.
double irregularity(const std::vector<double>& nearestDistances);

}  // namespace tvm
