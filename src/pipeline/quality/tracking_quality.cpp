#include "pipeline/quality/tracking_quality.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "pipeline/geometry/trajectory_metrics.h"
#include "pipeline/model/error.h"
#include "pipeline/quality/cell_volume_drift.h"
#include "pipeline/quality/ground_truth_error.h"
#include "pipeline/quality/neighbourhood_rigidity.h"
#include "pipeline/track/affinity_graph.h"
#include "pipeline/track/voxel_cells.h"

namespace tvm {

std::vector<int64_t> cellVoxelCounts(const VoxelGrid& grid, const Points& centers) {
  std::vector<int64_t> counts(static_cast<size_t>(centers.rows()), 0);
  if (centers.rows() == 0) return counts;
  const Points voxels = grid.occupiedCenters();
  for (int32_t c : assignToNearest(voxels, centers))
    ++counts[c];
  return counts;
}

double dfu(const std::vector<int64_t>& counts) {
  if (counts.empty()) return 0.0;
  double mean = 0;
  for (int64_t n : counts)
    mean += static_cast<double>(n);
  mean /= static_cast<double>(counts.size());
  if (mean == 0) return 0.0;
  double var = 0;
  for (int64_t n : counts)
    var += (n - mean) * (n - mean);
  return std::sqrt(var / static_cast<double>(counts.size())) / mean;
}

std::vector<int> centersOutside(const VoxelGrid& grid, const Points& centers) {
  std::vector<int> outside;
  const GridSpec& s = grid.spec();
  for (Eigen::Index c = 0; c < centers.rows(); ++c) {
    const Eigen::Vector3d g = (centers.row(c).cast<double>().transpose() - s.origin) / s.voxelSize;
    const Eigen::Vector3d f = g.array().floor();
    // Off-grid coordinates are outside; clamp before the integer cast.
    if ((f.array() < 0).any() || (f.array() >= s.dims.cast<double>().array()).any() ||
        !grid.inside(static_cast<int>(f.x()), static_cast<int>(f.y()), static_cast<int>(f.z())))
      outside.push_back(static_cast<int>(c));
  }
  return outside;
}

namespace {

double rms(double sumOfSquares, double count) {
  return count > 0 ? std::sqrt(sumOfSquares / count) : 0.0;
}

}  // namespace

SequenceQuality measureQuality(const Sequence& sequence, const std::vector<VoxelGrid>& grids,
                               const QualityOptions& options, const Progress& progress) {
  if (!sequence.hasCenters()) throw Error("inspect: '" + sequence.name + "' has no centers");
  if (grids.size() != sequence.frames.size())
    throw Error("inspect: " + std::to_string(grids.size()) + " grids for " +
                std::to_string(sequence.frames.size()) + " frames");
  const size_t F = grids.size();
  const int K = sequence.centersPerFrame();
  std::vector<Points> trajectories(F);
  for (size_t f = 0; f < F; ++f)
    trajectories[f] = *sequence.frames[f].centers;
  const bool withTransforms =
      options.truth != nullptr &&
      std::all_of(sequence.frames.begin() + 1, sequence.frames.end(), [&](const Frame& frame) {
        return frame.centerTransforms && static_cast<int>(frame.centerTransforms->size()) == K;
      });

  SequenceQuality q;
  q.frames.resize(F);
  q.centers.resize(static_cast<size_t>(K));
  q.voxelSize = grids.empty() ? 0.0 : grids[0].spec().voxelSize;
  q.meanSpacing = meanCenterSpacing(trajectories[0]);
  const auto neighbourhoods = nearestNeighbourhoods(trajectories[0], options.rigidityNeighbours);
  std::vector<std::vector<double>> truthErrors;
  if (options.truth) truthErrors = groundTruthSquaredErrors(trajectories, *options.truth);

  std::vector<std::vector<int64_t>> counts(F);
  std::vector<CellMoments> previousCells;
  double rigiditySum = 0, transformSum = 0;
  for (size_t f = 0; f < F; ++f) {
    report(progress, static_cast<double>(f) / static_cast<double>(F), "measuring");
    const Points& centers = trajectories[f];
    const VoxelSet voxels = voxelSetOf(grids[f]);
    const std::vector<CellMoments> cells =
        cellMoments(voxels, assignToNearest(voxels.centers, centers), K, withTransforms);
    counts[f].resize(static_cast<size_t>(K));
    for (int i = 0; i < K; ++i)
      counts[f][i] = cells[i].count;
    FrameQuality& frame = q.frames[f];
    frame.dfu = dfu(counts[f]);
    const std::vector<int> outside = centersOutside(grids[f], centers);
    frame.outside = static_cast<int>(outside.size());
    for (int i : outside)
      ++q.centers[i].framesOutside;
    frame.voxels = grids[f].occupiedCount();
    frame.emptyCells = std::count(counts[f].begin(), counts[f].end(), 0);
    if (f > 0) {
      const std::vector<double> rmsd = kabschRmsd(trajectories[f - 1], centers, neighbourhoods);
      double sum = 0;
      for (int i = 0; i < K; ++i) {
        sum += rmsd[i] * rmsd[i];
        q.centers[i].kabschRmsd += rmsd[i] * rmsd[i];
      }
      frame.kabschRmsd = rms(sum, K);
      rigiditySum += sum;
    }
    if (options.truth) {
      double sum = 0;
      for (int i = 0; i < K; ++i) {
        sum += truthErrors[f][i];
        q.centers[i].groundTruthRmse += truthErrors[f][i];
      }
      frame.groundTruthMse = K > 0 ? sum / K : 0.0;
    }
    if (withTransforms && f > 0) {
      const auto& transforms = *sequence.frames[f].centerTransforms;
      double sum = 0;
      for (int i = 0; i < K; ++i) {
        const AffineMap truth =
            groundTruthMotion(*options.truth, static_cast<int>(f - 1), static_cast<int>(f),
                              trajectories[f - 1].row(i).transpose());
        const double e = meanMapErrorSquared(toAffine(transforms[i]), truth, previousCells[i]);
        sum += e;
        q.centers[i].transformError += e;
      }
      frame.transformError = K > 0 ? sum / K : 0.0;
      transformSum += frame.transformError;
    }
    if (withTransforms) previousCells = cells;
  }

  const std::vector<std::vector<double>> drift = cellVolumeDrift(counts);
  double driftSum = 0;
  for (size_t f = 0; f < F; ++f) {
    double sum = 0;
    for (int i = 0; i < K; ++i) {
      sum += drift[f][i] * drift[f][i];
      q.centers[i].volumeDrift += drift[f][i] * drift[f][i];
      q.centers[i].meanVoxels += static_cast<double>(counts[f][i]) / static_cast<double>(F);
    }
    q.frames[f].volumeDrift = rms(sum, K);
    driftSum += sum;
  }
  const std::vector<double> nearest = nearestTrajectoryDistances(trajectories);
  for (int i = 0; i < K; ++i) {
    CenterQuality& c = q.centers[i];
    c.nearestTrajectory = nearest.empty() ? 0.0 : nearest[i];
    c.volumeDrift = rms(c.volumeDrift, static_cast<double>(F));
    c.kabschRmsd = rms(c.kabschRmsd, static_cast<double>(F - 1));
    c.groundTruthRmse = rms(c.groundTruthRmse, static_cast<double>(F));
    c.transformError = F > 1 ? c.transformError / static_cast<double>(F - 1) : 0.0;
  }

  for (const FrameQuality& f : q.frames) {
    q.meanDfu += f.dfu / static_cast<double>(F);
    q.maxDfu = std::max(q.maxDfu, f.dfu);
    q.maxOutside = std::max(q.maxOutside, f.outside);
    q.totalOutside += f.outside;
    q.maxVolumeDrift = std::max(q.maxVolumeDrift, f.volumeDrift);
    q.maxKabschRmsd = std::max(q.maxKabschRmsd, f.kabschRmsd);
    q.groundTruthMse += f.groundTruthMse / static_cast<double>(F);
    q.maxGroundTruthMse = std::max(q.maxGroundTruthMse, f.groundTruthMse);
  }
  q.pcaComponents = options.pcaComponents;
  q.pcaCompactness = pcaCompactness(trajectories, options.pcaComponents);
  q.irregularity = irregularity(nearest);
  q.volumeDrift = rms(driftSum, static_cast<double>(F) * K);
  q.kabschRmsd = rms(rigiditySum, static_cast<double>(F - 1) * K);
  q.hasGroundTruth = options.truth != nullptr;
  q.hasTransformError = withTransforms && F > 1;
  q.transformError = F > 1 ? transformSum / static_cast<double>(F - 1) : 0.0;
  report(progress, 1.0, "measuring");
  return q;
}

SequenceQuality measureQuality(const Sequence& sequence, const VoxelizerOptions& voxelizer,
                               const QualityOptions& options, const Progress& progress) {
  if (!sequence.hasCenters()) throw Error("inspect: '" + sequence.name + "' has no centers");
  const auto part = [&](double from, double to) -> Progress {
    if (!progress) return {};
    return [=](double f, std::string_view s) { return progress(from + (to - from) * f, s); };
  };
  const SequenceVoxels voxels = voxelizeSequence(sequence, voxelizer, part(0.0, 0.6));
  return measureQuality(sequence, voxels.grids, options, part(0.6, 1.0));
}

}  // namespace tvm
