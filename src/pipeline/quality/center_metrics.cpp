#include "pipeline/quality/center_metrics.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "pipeline/model/error.h"
#include "pipeline/quality/cell_volume_drift.h"
#include "pipeline/quality/fast_kabsch_rmsd.h"
#include "pipeline/quality/nearest_center_counts.h"
#include "pipeline/quality/nearest_other_center.h"
#include "pipeline/quality/neighbourhood_rigidity.h"
#include "pipeline/quality/pca_residual.h"
#include "pipeline/quality/tracking_quality.h"
#include "pipeline/track/affinity_graph.h"

namespace tvm {

namespace detail {

void checkCenterMetricsInputs(const std::vector<Points>& centers,
                              const std::vector<VoxelGrid>& grids,
                              const CenterMetricsOptions& options) {
  if (centers.empty() || centers[0].rows() == 0) throw Error("quality: no centers to measure");
  if (grids.size() != centers.size())
    throw Error("quality: " + std::to_string(grids.size()) + " voxel grids for " +
                std::to_string(centers.size()) + " frames");
  for (size_t f = 1; f < centers.size(); ++f)
    if (centers[f].rows() != centers[0].rows())
      throw Error("quality: frame " + std::to_string(f) + " has " +
                  std::to_string(centers[f].rows()) + " centers, frame 0 has " +
                  std::to_string(centers[0].rows()));
  if (!options.truth) return;
  if (options.truth->size() != centers.size())
    throw Error("quality: the truth has " + std::to_string(options.truth->size()) +
                " frames, the tracking " + std::to_string(centers.size()));
  for (size_t f = 0; f < centers.size(); ++f)
    if ((*options.truth)[f].rows() != centers[0].rows())
      throw Error("quality: the truth's frame " + std::to_string(f) + " has " +
                  std::to_string((*options.truth)[f].rows()) + " centers, the tracking " +
                  std::to_string(centers[0].rows()));
}

void setCellMetrics(CenterMetricsTable& table) {
  const int F = table.frames(), K = table.centers();
  table.add(CenterMetric::Uniformity);
  table.add(CenterMetric::CellVolumeDrift);
  std::vector<std::vector<int64_t>> counts(static_cast<size_t>(F));
  for (int f = 0; f < F; ++f) {
    const auto cells = std::span(table.cellVoxels).subspan(static_cast<size_t>(f) * K, K);
    counts[f].assign(cells.begin(), cells.end());
    const double mean = static_cast<double>(table.frameVoxels[f]) / K;
    std::span<float> u = table.frame(CenterMetric::Uniformity, f);
    for (int i = 0; i < K; ++i)
      u[i] = mean > 0 ? static_cast<float>(cells[i] / mean - 1.0) : 0.0f;
  }
  const std::vector<std::vector<double>> drift = cellVolumeDrift(counts);
  for (int f = 0; f < F; ++f)
    std::transform(drift[f].begin(), drift[f].end(),
                   table.frame(CenterMetric::CellVolumeDrift, f).begin(),
                   [](double d) { return static_cast<float>(d); });
}

}  // namespace detail

namespace {

// Everything of frame f that needs frame f (and its neighbours in time) only.
struct FrameMeasure {
  const std::vector<Points>& centers;
  const std::vector<VoxelGrid>& grids;
  const CenterMetricsOptions& options;
  const std::vector<std::vector<int>>& neighbourhoods;
  const std::vector<int>& nearestInFirst;  // each center's nearest other in frame 0, or −1
  CenterMetricsTable& table;

  void operator()(int f) const {
    const Points& c = centers[f];
    const int K = table.centers(), F = table.frames();
    const std::vector<int64_t> counts = nearestCenterCounts(grids[f], c);
    std::copy(counts.begin(), counts.end(), table.cellVoxels.begin() + static_cast<size_t>(f) * K);
    table.frameVoxels[f] = grids[f].occupiedCount();

    std::span<float> outside = table.frame(CenterMetric::Outside, f);
    for (int i : centersOutside(grids[f], c))
      outside[i] = 1.0f;

    std::span<float> rmsd = table.frame(CenterMetric::KabschRmsd, f);
    if (f > 0)
      for (int i = 0; i < K; ++i)
        rmsd[i] = static_cast<float>(fastKabschRmsd(centers[f - 1], c, neighbourhoods[i]));

    std::span<float> smooth = table.frame(CenterMetric::Smoothness, f);
    if (f > 0 && f + 1 < F)
      for (int i = 0; i < K; ++i)
        smooth[i] = static_cast<float>((centers[f + 1].row(i).cast<double>() -
                                        2.0 * c.row(i).cast<double>() +
                                        centers[f - 1].row(i).cast<double>())
                                           .norm());

    measureIrregularity(c, nearestInFirst, table.frame(CenterMetric::Irregularity, f));

    if (options.truth) {
      std::span<float> error = table.frame(CenterMetric::GroundTruthError, f);
      const Points& t = (*options.truth)[f];
      for (int i = 0; i < K; ++i)
        error[i] = static_cast<float>((c.row(i).cast<double>() - t.row(i).cast<double>()).norm());
    }
  }

  // Nearest other center's distance against the frame's mean of it.
  static void measureIrregularity(const Points& c, const std::vector<int>& hint,
                                  std::span<float> out) {
    const std::vector<float> d = nearestOtherDistances(c, hint);
    if (d.empty()) return;
    double mean = 0;
    for (float v : d)
      mean += v / static_cast<double>(d.size());
    for (size_t i = 0; i < d.size(); ++i)
      out[i] = mean > 0 ? static_cast<float>(d[i] / mean - 1.0) : 0.0f;
  }
};

}  // namespace

CenterMetricsTable measureCenterMetrics(const std::vector<Points>& centers,
                                        const std::vector<VoxelGrid>& grids,
                                        const CenterMetricsOptions& options,
                                        const Progress& progress) {
  detail::checkCenterMetricsInputs(centers, grids, options);
  const int F = static_cast<int>(centers.size()), K = static_cast<int>(centers[0].rows());
  CenterMetricsTable table(F, K);
  for (CenterMetric m : {CenterMetric::Outside, CenterMetric::KabschRmsd,
                         CenterMetric::Irregularity, CenterMetric::Smoothness})
    table.add(m);
  if (options.truth) table.add(CenterMetric::GroundTruthError);
  table.voxelSize = grids[0].spec().voxelSize;
  table.meanSpacing = meanCenterSpacing(centers[0]);
  table.pcaComponents = options.pcaComponents;
  table.rigidityNeighbours = options.rigidityNeighbours;
  const std::vector<std::vector<int>> neighbourhoods =
      nearestNeighbourhoods(centers[0], options.rigidityNeighbours);
  std::vector<int> nearestInFirst(static_cast<size_t>(K), -1);
  for (int i = 0; i < K; ++i)
    if (neighbourhoods[i].size() > 1) nearestInFirst[i] = neighbourhoods[i][1];
  const FrameMeasure measure{centers, grids, options, neighbourhoods, nearestInFirst, table};

  // Frames in parallel, a batch at a time, so progress and cancel are heard on this thread.
  constexpr int kBatch = 16;
  for (int from = 0; from < F; from += kBatch) {
    report(progress, 0.9 * from / F, "measuring centers");
    tbb::parallel_for(from, std::min(F, from + kBatch), [&](int f) { measure(f); });
  }
  detail::setCellMetrics(table);
  report(progress, 0.9, "PCA residual");
  PcaResidual pca = pcaResidual(centers, options.pcaComponents);
  table.add(CenterMetric::PcaResidual);
  std::copy(pca.distance.begin(), pca.distance.end(),
            table.values(CenterMetric::PcaResidual).begin());
  table.pcaEnergy = pca.energy;
  table.pcaResidualEnergy = pca.residualEnergy;
  report(progress, 1.0, "measuring centers");
  return table;
}

}  // namespace tvm
