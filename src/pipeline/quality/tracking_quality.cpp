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

// What measureQuality works from: the centers as trajectories, the frame-0 neighbourhoods the
// rigidity is measured on, the truth's errors (given a truth) and whether every frame after
// the first has transforms to compare with the truth's motion.
struct Measuring {
  const Sequence& sequence;
  const QualityOptions& options;
  size_t F;
  int K;
  std::vector<Points> trajectories;
  std::vector<std::vector<int>> neighbourhoods;
  std::vector<std::vector<double>> truthErrors;
  bool withTransforms;

  Measuring(const Sequence& s, const QualityOptions& o)
      : sequence(s), options(o), F(s.frames.size()), K(s.centersPerFrame()), trajectories(F) {
    for (size_t f = 0; f < F; ++f)
      trajectories[f] = *sequence.frames[f].centers;
    withTransforms =
        options.truth != nullptr &&
        std::all_of(sequence.frames.begin() + 1, sequence.frames.end(), [&](const Frame& frame) {
          return frame.centerTransforms && static_cast<int>(frame.centerTransforms->size()) == K;
        });
    neighbourhoods = nearestNeighbourhoods(trajectories[0], options.rigidityNeighbours);
    if (options.truth) truthErrors = groundTruthSquaredErrors(trajectories, *options.truth);
  }

  // Frame f's cells (its voxels by nearest center; second moments when transforms are
  // measured), their voxel counts, its DFU and the centers outside.
  std::vector<CellMoments> measureCells(size_t f, const VoxelGrid& grid, SequenceQuality& q,
                                        std::vector<int64_t>& counts) const {
    const Points& centers = trajectories[f];
    const VoxelSet voxels = voxelSetOf(grid);
    std::vector<CellMoments> cells =
        cellMoments(voxels, assignToNearest(voxels.centers, centers), K, withTransforms);
    counts.resize(static_cast<size_t>(K));
    for (int i = 0; i < K; ++i)
      counts[i] = cells[i].count;
    FrameQuality& frame = q.frames[f];
    frame.dfu = dfu(counts);
    const std::vector<int> outside = centersOutside(grid, centers);
    frame.outside = static_cast<int>(outside.size());
    for (int i : outside)
      ++q.centers[i].framesOutside;
    frame.voxels = grid.occupiedCount();
    frame.emptyCells = std::count(counts.begin(), counts.end(), 0);
    return cells;
  }

  // Frame f's (≥ 1) Kabsch RMSD from frame f − 1 per center; returns the frame's sum of squares.
  double measureRigidity(size_t f, SequenceQuality& q) const {
    const std::vector<double> rmsd =
        kabschRmsd(trajectories[f - 1], trajectories[f], neighbourhoods);
    double sum = 0;
    for (int i = 0; i < K; ++i) {
      sum += rmsd[i] * rmsd[i];
      q.centers[i].kabschRmsd += rmsd[i] * rmsd[i];
    }
    q.frames[f].kabschRmsd = rms(sum, K);
    return sum;
  }

  void measureTruthError(size_t f, SequenceQuality& q) const {
    double sum = 0;
    for (int i = 0; i < K; ++i) {
      sum += truthErrors[f][i];
      q.centers[i].groundTruthRmse += truthErrors[f][i];
    }
    q.frames[f].groundTruthMse = K > 0 ? sum / K : 0.0;
  }

  // Frame f's (≥ 1) transforms against the truth's motion over frame f − 1's cells.
  void measureTransformError(size_t f, const std::vector<CellMoments>& previousCells,
                             SequenceQuality& q) const {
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
    q.frames[f].transformError = K > 0 ? sum / K : 0.0;
  }

  // Cell-volume drift per frame and center; returns the sum of squares over all.
  double measureVolumeDrift(const std::vector<std::vector<int64_t>>& counts,
                            SequenceQuality& q) const {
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
    return driftSum;
  }

  // The centers' sums over frames become their RMS and means.
  void finishCenters(const std::vector<double>& nearest, SequenceQuality& q) const {
    for (int i = 0; i < K; ++i) {
      CenterQuality& c = q.centers[i];
      c.nearestTrajectory = nearest.empty() ? 0.0 : nearest[i];
      c.volumeDrift = rms(c.volumeDrift, static_cast<double>(F));
      c.kabschRmsd = rms(c.kabschRmsd, static_cast<double>(F - 1));
      c.groundTruthRmse = rms(c.groundTruthRmse, static_cast<double>(F));
      c.transformError = F > 1 ? c.transformError / static_cast<double>(F - 1) : 0.0;
    }
  }

  // The sequence's means and worst frames, from the frames'.
  void summarizeFrames(SequenceQuality& q) const {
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
  }
};

}  // namespace

SequenceQuality measureQuality(const Sequence& sequence, const std::vector<VoxelGrid>& grids,
                               const QualityOptions& options, const Progress& progress) {
  if (!sequence.hasCenters()) throw Error("inspect: '" + sequence.name + "' has no centers");
  if (grids.size() != sequence.frames.size())
    throw Error("inspect: " + std::to_string(grids.size()) + " grids for " +
                std::to_string(sequence.frames.size()) + " frames");
  const Measuring m(sequence, options);
  const size_t F = m.F;
  const int K = m.K;
  SequenceQuality q;
  q.frames.resize(F);
  q.centers.resize(static_cast<size_t>(K));
  q.voxelSize = grids.empty() ? 0.0 : grids[0].spec().voxelSize;
  q.meanSpacing = meanCenterSpacing(m.trajectories[0]);

  std::vector<std::vector<int64_t>> counts(F);
  std::vector<CellMoments> previousCells;
  double rigiditySum = 0, transformSum = 0;
  for (size_t f = 0; f < F; ++f) {
    report(progress, static_cast<double>(f) / static_cast<double>(F), "measuring");
    std::vector<CellMoments> cells = m.measureCells(f, grids[f], q, counts[f]);
    if (f > 0) rigiditySum += m.measureRigidity(f, q);
    if (options.truth) m.measureTruthError(f, q);
    if (m.withTransforms && f > 0) {
      m.measureTransformError(f, previousCells, q);
      transformSum += q.frames[f].transformError;
    }
    if (m.withTransforms) previousCells = std::move(cells);
  }
  const double driftSum = m.measureVolumeDrift(counts, q);
  const std::vector<double> nearest = nearestTrajectoryDistances(m.trajectories);
  m.finishCenters(nearest, q);
  m.summarizeFrames(q);
  q.pcaComponents = options.pcaComponents;
  q.pcaCompactness = pcaCompactness(m.trajectories, options.pcaComponents);
  q.irregularity = irregularity(nearest);
  q.volumeDrift = rms(driftSum, static_cast<double>(F) * K);
  q.kabschRmsd = rms(rigiditySum, static_cast<double>(F - 1) * K);
  q.hasGroundTruth = options.truth != nullptr;
  q.hasTransformError = m.withTransforms && F > 1;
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
