#include "pipeline/track/arap_update.h"

#include <tbb/parallel_for.h>

#include <cmath>

#include "pipeline/geometry/kabsch.h"

namespace tvm {

bool insideGrid(const VoxelGrid& grid, const Eigen::Vector3d& p) {
  const GridSpec& s = grid.spec();
  const Eigen::Vector3d f = ((p - s.origin) / s.voxelSize).array().floor();
  if ((f.array() < 0).any() || (f.array() >= s.dims.cast<double>().array()).any()) return false;
  return grid.inside(static_cast<int>(f.x()), static_cast<int>(f.y()), static_cast<int>(f.z()));
}

ElasticTarget elasticTarget(int i, const Points& rest, const Points& current,
                            const AffinityGraph& graph, const VoxelGrid& grid,
                            const TrackingSettings& settings) {
  ElasticTarget target;
  if (settings.restShapeWeight <= 0) return target;
  const auto rows = graph.neighbours(i);
  const auto weights = graph.weights(i);
  const RigidTransform fromRest = kabsch(rest, current, rows, weights);
  target.position =
      (fromRest.rotation * rest.row(i).transpose() + fromRest.translation).cast<double>();
  // Where the target is outside the volume, the volume changed there (a hole opened, parts
  // merged or split) and frame 0's shape no longer holds: the term is dropped.
  if (!insideGrid(grid, target.position)) return target;
  target.weight = settings.restShapeWeight;
  const double tolerance = settings.restShapeTolerance * grid.spec().voxelSize;
  if (!std::isfinite(tolerance)) return target;
  // Held where the neighbourhood kept frame 0's shape, let go where it deforms.
  double residual = 0, total = 0;
  for (size_t n = 0; n < rows.size(); ++n) {
    const Eigen::Vector3f moved =
        fromRest.rotation * rest.row(rows[n]).transpose() + fromRest.translation;
    residual += weights[n] * (moved - current.row(rows[n]).transpose()).squaredNorm();
    total += weights[n];
  }
  if (total > 0) target.weight *= std::exp(-residual / total / (tolerance * tolerance));
  return target;
}

namespace {

Eigen::Vector3d updateTarget(const Eigen::Vector3d& p, const Eigen::Vector3d& x,
                             const ElasticTarget& r, const TrackingSettings& settings) {
  const double beta = settings.beta;
  if (!settings.restShapeBlend)
    return (p + beta * x + r.weight * r.position) / (1.0 + beta + r.weight);
  // The elastic term shares the shape prior with the plastic one instead of adding to it, so
  // the data term keeps its published share β / (1 + β) of the update.
  const Eigen::Vector3d shape = (p + r.weight * r.position) / (1.0 + r.weight);
  return (shape + beta * x) / (1.0 + beta);
}

}  // namespace

ArapStep arapStep(const ArapFrames& frames, const std::vector<CellMoments>& cells,
                  const AffinityGraph& graph, const VoxelGrid& grid,
                  const TrackingSettings& settings) {
  const int K = static_cast<int>(frames.current.rows());
  ArapStep step;
  step.next.resize(K, 3);
  step.transforms.resize(static_cast<size_t>(K));
  std::vector<double> move(static_cast<size_t>(K)), eu(static_cast<size_t>(K)),
      es(static_cast<size_t>(K));
  tbb::parallel_for(0, K, [&](int i) {
    const RigidTransform motion =
        kabsch(frames.previous, frames.current, graph.neighbours(i), graph.weights(i));
    step.transforms[i] = motion;
    const Eigen::Vector3d c = frames.current.row(i).cast<double>().transpose();
    const Eigen::Vector3d p =
        (motion.rotation * frames.previous.row(i).transpose() + motion.translation).cast<double>();
    const Eigen::Vector3d x = cells[i].count > 0 ? cells[i].mean : p;
    const ElasticTarget r = elasticTarget(i, frames.rest, frames.current, graph, grid, settings);
    const Eigen::Vector3d target = updateTarget(p, x, r, settings);
    const Eigen::Vector3d updated = c + settings.overRelaxation * (target - c);
    step.next.row(i) = updated.cast<float>().transpose();
    move[i] = (updated - c).norm();
    eu[i] = 0.5 * (c - x).squaredNorm();
    es[i] = 0.5 * (c - p).squaredNorm();
  });
  for (int i = 0; i < K; ++i) {
    step.lastMove = std::max(step.lastMove, move[i]);
    step.uniformityEnergy += eu[i];
    step.smoothnessEnergy += es[i];
  }
  return step;
}

}  // namespace tvm
