#include "pipeline/quality/tracking_quality.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "pipeline/model/error.h"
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

SequenceQuality summarize(std::vector<FrameQuality> frames) {
  SequenceQuality q;
  q.frames = std::move(frames);
  for (const FrameQuality& f : q.frames) {
    q.meanDfu += f.dfu / static_cast<double>(q.frames.size());
    q.maxDfu = std::max(q.maxDfu, f.dfu);
    q.maxOutside = std::max(q.maxOutside, f.outside);
    q.totalOutside += f.outside;
  }
  return q;
}

SequenceQuality measureQuality(const Sequence& sequence, const std::vector<VoxelGrid>& grids) {
  if (!sequence.hasCenters()) throw Error("inspect: '" + sequence.name + "' has no centers");
  if (grids.size() != sequence.frames.size())
    throw Error("inspect: " + std::to_string(grids.size()) + " grids for " +
                std::to_string(sequence.frames.size()) + " frames");
  std::vector<FrameQuality> frames(grids.size());
  for (size_t f = 0; f < grids.size(); ++f) {
    const Points& centers = *sequence.frames[f].centers;
    const auto counts = cellVoxelCounts(grids[f], centers);
    frames[f].dfu = dfu(counts);
    frames[f].outside = static_cast<int>(centersOutside(grids[f], centers).size());
    frames[f].voxels = grids[f].occupiedCount();
    frames[f].emptyCells = std::count(counts.begin(), counts.end(), 0);
  }
  return summarize(std::move(frames));
}

SequenceQuality measureQuality(const Sequence& sequence, const VoxelizerOptions& options,
                               const Progress& progress) {
  if (!sequence.hasCenters()) throw Error("inspect: '" + sequence.name + "' has no centers");
  const SequenceVoxels voxels = voxelizeSequence(sequence, options, progress);
  return measureQuality(sequence, voxels.grids);
}

}  // namespace tvm
