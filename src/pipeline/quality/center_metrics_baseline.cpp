#include "pipeline/quality/center_metrics_baseline.h"

#include <cmath>

#include "pipeline/geometry/point_index.h"
#include "pipeline/quality/neighbourhood_rigidity.h"
#include "pipeline/quality/pca_residual.h"
#include "pipeline/quality/tracking_quality.h"
#include "pipeline/track/affinity_graph.h"
#include "pipeline/track/voxel_cells.h"

namespace tvm {

namespace {

double distance(const Points& a, Eigen::Index i, const Points& b, Eigen::Index j) {
  return (a.row(i).cast<double>() - b.row(j).cast<double>()).norm();
}

void measureFrame(const std::vector<Points>& centers, const std::vector<VoxelGrid>& grids,
                  const CenterMetricsOptions& options,
                  const std::vector<std::vector<int>>& neighbourhoods, int f,
                  CenterMetricsTable& t) {
  const Points& c = centers[f];
  const int K = t.centers(), F = t.frames();
  for (int32_t cell : assignToNearest(grids[f].occupiedCenters(), c))
    ++t.cellVoxels[static_cast<size_t>(f) * K + cell];
  t.frameVoxels[f] = grids[f].occupiedCount();
  for (int i : centersOutside(grids[f], c))
    t.frame(CenterMetric::Outside, f)[i] = 1.0f;
  if (f > 0) {
    const std::vector<double> rmsd = kabschRmsd(centers[f - 1], c, neighbourhoods);
    for (int i = 0; i < K; ++i)
      t.frame(CenterMetric::KabschRmsd, f)[i] = static_cast<float>(rmsd[i]);
  }
  if (f > 0 && f + 1 < F)
    for (int i = 0; i < K; ++i) {
      Eigen::Vector3d second = Eigen::Vector3d::Zero();
      for (int a = 0; a < 3; ++a)
        second[a] =
            static_cast<double>(centers[f + 1](i, a)) - 2.0 * c(i, a) + centers[f - 1](i, a);
      t.frame(CenterMetric::Smoothness, f)[i] = static_cast<float>(second.norm());
    }
  if (K >= 2) {
    const PointIndex index(c);
    std::vector<double> nearest(static_cast<size_t>(K));
    double mean = 0;
    for (int i = 0; i < K; ++i) {
      int32_t ids[2];
      float d2[2];
      index.nearest(c.row(i).data(), 2, ids, d2);
      nearest[i] = distance(c, i, c, ids[0] == i ? ids[1] : ids[0]);
      mean += nearest[i] / K;
    }
    for (int i = 0; i < K; ++i)
      t.frame(CenterMetric::Irregularity, f)[i] =
          mean > 0 ? static_cast<float>(nearest[i] / mean - 1.0) : 0.0f;
  }
  if (options.truth)
    for (int i = 0; i < K; ++i)
      t.frame(CenterMetric::GroundTruthError, f)[i] =
          static_cast<float>(distance(c, i, (*options.truth)[f], i));
}

}  // namespace

CenterMetricsTable measureCenterMetricsBaseline(const std::vector<Points>& centers,
                                                const std::vector<VoxelGrid>& grids,
                                                const CenterMetricsOptions& options) {
  detail::checkCenterMetricsInputs(centers, grids, options);
  const int F = static_cast<int>(centers.size()), K = static_cast<int>(centers[0].rows());
  CenterMetricsTable t(F, K);
  for (CenterMetric m : {CenterMetric::Outside, CenterMetric::KabschRmsd,
                         CenterMetric::Irregularity, CenterMetric::Smoothness})
    t.add(m);
  if (options.truth) t.add(CenterMetric::GroundTruthError);
  t.voxelSize = grids[0].spec().voxelSize;
  t.meanSpacing = meanCenterSpacing(centers[0]);
  t.pcaComponents = options.pcaComponents;
  t.rigidityNeighbours = options.rigidityNeighbours;
  const auto neighbourhoods = nearestNeighbourhoods(centers[0], options.rigidityNeighbours);
  for (int f = 0; f < F; ++f)
    measureFrame(centers, grids, options, neighbourhoods, f, t);
  detail::setCellMetrics(t);
  const PcaResidual pca = pcaResidualByFullEigensolver(centers, options.pcaComponents);
  t.add(CenterMetric::PcaResidual);
  std::copy(pca.distance.begin(), pca.distance.end(), t.values(CenterMetric::PcaResidual).begin());
  t.pcaEnergy = pca.energy;
  t.pcaResidualEnergy = pca.residualEnergy;
  return t;
}

}  // namespace tvm
