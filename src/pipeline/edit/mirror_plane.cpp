#include "pipeline/edit/mirror_plane.h"

#include <tbb/parallel_for.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "pipeline/model/error.h"

namespace tvm {

namespace {

// Nearest center to each reflected center (brute force: a stroke's map is made once, K is
// thousands), with its distance.
void nearestReflected(const Points& centers, const MirrorPlane& plane, std::vector<int32_t>& to,
                      std::vector<float>& distance) {
  const int k = static_cast<int>(centers.rows());
  to.assign(k, 0);
  distance.assign(k, 0);
  tbb::parallel_for(0, k, [&](int i) {
    const Eigen::Vector3f r = plane.reflect(centers.row(i).transpose());
    float best = std::numeric_limits<float>::infinity();
    for (int j = 0; j < k; ++j) {
      const float d = (centers.row(j).transpose() - r).squaredNorm();
      if (d < best) best = d, to[i] = j;
    }
    distance[i] = std::sqrt(best);
  });
}

// Reflection ICP: match each reflected center to its nearest center, keep the closer half of
// the matches (centers sampled on one side only have no true mirror), fit the plane to them
// in closed form (normal: the main direction of the pairs' differences; offset: their
// midpoints'), until it settles.
MirrorPlane refit(const Points& centers, const MirrorPlane& start) {
  MirrorPlane plane = start;
  std::vector<int32_t> to;
  std::vector<float> distance;
  for (int iteration = 0; iteration < 30; ++iteration) {
    nearestReflected(centers, plane, to, distance);
    std::vector<float> sorted = distance;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const float median = sorted[sorted.size() / 2];
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    Eigen::Vector3d midpoints = Eigen::Vector3d::Zero();
    int used = 0;
    for (int i = 0; i < centers.rows(); ++i) {
      if (distance[i] > median) continue;
      const Eigen::Vector3d a = centers.row(i).transpose().cast<double>();
      const Eigen::Vector3d b = centers.row(to[i]).transpose().cast<double>();
      scatter += (a - b) * (a - b).transpose();
      midpoints += 0.5 * (a + b);
      ++used;
    }
    if (!(scatter.trace() > 0)) break;  // every center its own mirror: nothing to refit by
    midpoints /= used;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
    Eigen::Vector3d n = eigen.eigenvectors().col(2);
    if (n.dot(plane.normal.cast<double>()) < 0) n = -n;
    MirrorPlane next{n.cast<float>(), static_cast<float>(n.dot(midpoints))};
    const bool settled =
        (next.normal - plane.normal).norm() < 1e-6f &&
        std::abs(next.offset - plane.offset) < 1e-6f * (1 + std::abs(plane.offset));
    plane = next;
    if (settled) break;
  }
  return plane;
}

// The offset with the smallest mean mirror distance near the plane's, by a shrinking search
// over ± `reach` (the matches' midpoints are a biased estimate where sampling is uneven).
MirrorPlane refineOffset(const Points& centers, MirrorPlane plane, double reach) {
  double best = meanMirrorDistance(centers, plane);
  for (int round = 0; round < 12; ++round, reach *= 0.5)
    for (int side : {-1, 1}) {
      MirrorPlane trial = plane;
      trial.offset = static_cast<float>(plane.offset + side * reach);
      const double d = meanMirrorDistance(centers, trial);
      if (d < best) best = d, plane = trial;
    }
  return plane;
}

}  // namespace

MirrorPlane validMirrorPlane(const Eigen::Vector3f& normal, float offset) {
  if (!normal.allFinite() || !(normal.norm() > 0) || !std::isfinite(offset))
    throw Error("mirror plane needs a finite non-zero normal and a finite offset");
  return {normal.normalized(), offset};
}

double meanMirrorDistance(const Points& centers, const MirrorPlane& plane) {
  std::vector<int32_t> to;
  std::vector<float> distance;
  nearestReflected(centers, plane, to, distance);
  double sum = 0;
  for (float d : distance)
    sum += d;
  return distance.empty() ? 0.0 : sum / static_cast<double>(distance.size());
}

MirrorPlane findMirrorPlane(const Points& centers) {
  if (centers.rows() < 2) throw Error("a mirror plane needs at least two centers");
  const Eigen::Vector3d mean = centers.cast<double>().colwise().mean().transpose();
  const Eigen::MatrixXd centred = centers.cast<double>().rowwise() - mean.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pca(centred.transpose() * centred);
  MirrorPlane best;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector3d n = pca.eigenvectors().col(axis);
    MirrorPlane plane = refit(centers, {n.cast<float>(), static_cast<float>(n.dot(mean))});
    plane = refineOffset(centers, plane, meanMirrorDistance(centers, plane));
    const double d = meanMirrorDistance(centers, plane);
    if (d < bestDistance) bestDistance = d, best = plane;
  }
  return best;
}

std::vector<int32_t> mirroredCenterMap(const Points& centers, const MirrorPlane& plane) {
  std::vector<int32_t> to;
  std::vector<float> distance;
  nearestReflected(centers, plane, to, distance);
  return to;
}

}  // namespace tvm
