#include "pipeline/track/affinity_graph.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "pipeline/geometry/point_index.h"

namespace tvm {

double meanCenterSpacing(const Points& centers) {
  if (centers.rows() < 2) return 1.0;
  const PointIndex index(centers);
  double sum = 0;
  for (Eigen::Index i = 0; i < centers.rows(); ++i) {
    int32_t ids[2];
    float d2[2];
    index.nearest(centers.row(i).data(), 2, ids, d2);
    sum += std::sqrt(static_cast<double>(d2[1]));
  }
  return sum / static_cast<double>(centers.rows());
}

double motionDistanceSquared(const RigidTransform& a, const RigidTransform& b,
                             const CellMoments& cell) {
  const Eigen::Matrix3d M = (a.rotation - b.rotation).cast<double>();
  const Eigen::Vector3d d = (a.translation - b.translation).cast<double>();
  return std::max(0.0, (M * cell.second * M.transpose()).trace() + 2.0 * d.dot(M * cell.mean) +
                           d.squaredNorm());
}

AffinityGraph::AffinityGraph(const Points& firstCenters, double spacing,
                             const TrackingSettings& settings)
    : settings_(settings) {
  const double rhoP = settings.proximityFalloff * spacing, rhoM = settings.motionFalloff * spacing;
  sigmaP_ = -std::log(0.5) / (rhoP * rhoP);
  sigmaM_ = -std::log(0.01) / (rhoM * rhoM);
  // exp(−σ_p r²) ≥ μ within r² = ln(1/μ)/σ_p; brute force over pairs is fine for K ≤ ~10⁴.
  const double r2 = std::log(1.0 / settings.mu) / sigmaP_;
  const Eigen::Index K = firstCenters.rows();
  start_.push_back(0);
  for (Eigen::Index i = 0; i < K; ++i) {
    neighbour_.push_back(static_cast<int>(i));
    for (Eigen::Index j = 0; j < K; ++j)
      if (j != i && (firstCenters.row(i) - firstCenters.row(j)).squaredNorm() <= r2)
        neighbour_.push_back(static_cast<int>(j));
    start_.push_back(static_cast<int>(neighbour_.size()));
  }
  filtered_.assign(neighbour_.size(), 1.0f);  // ã^0 = a^p enters through updateWeights
  weight_.assign(neighbour_.size(), 0.0f);
  updateWeights(firstCenters);
  // ã^0 = a^p: store the frame-0 proximity as the filter state.
  filtered_ = weight_;
}

std::span<const int> AffinityGraph::neighbours(int i) const {
  return {neighbour_.data() + start_[i], static_cast<size_t>(start_[i + 1] - start_[i])};
}
std::span<const float> AffinityGraph::weights(int i) const {
  return {weight_.data() + start_[i], static_cast<size_t>(start_[i + 1] - start_[i])};
}

void AffinityGraph::updateWeights(const Points& previous) {
  tbb::parallel_for(0, size(), [&](int i) {
    for (int p = start_[i]; p < start_[i + 1]; ++p) {
      const double d2 = (previous.row(i) - previous.row(neighbour_[p])).squaredNorm();
      const double w = std::exp(-sigmaP_ * d2) * filtered_[p];
      weight_[p] = w >= settings_.mu ? static_cast<float>(w) : 0.0f;
    }
  });
}

void AffinityGraph::updateMotion(const std::vector<RigidTransform>& transforms,
                                 const std::vector<CellMoments>& cells) {
  tbb::parallel_for(0, size(), [&](int i) {
    for (int p = start_[i]; p < start_[i + 1]; ++p) {
      const double m = std::exp(
          -sigmaM_ * motionDistanceSquared(transforms[i], transforms[neighbour_[p]], cells[i]));
      filtered_[p] =
          settings_.filter == AffinityFilter::Iir
              ? static_cast<float>(settings_.alpha * m + (1 - settings_.alpha) * filtered_[p])
              : std::min(filtered_[p], static_cast<float>(m));
    }
  });
}

}  // namespace tvm
