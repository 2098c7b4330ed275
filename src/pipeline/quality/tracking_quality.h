#pragma once
// Tracking-quality report for QA (issue #5 step 5), per frame, per center and overall: how
// evenly the centers split each frame's volume (DFU), centers outside it, how compact and
// how evenly spaced the trajectories are (PCA compactness, irregularity), whether cells keep
// their share of the volume (drift), how rigidly neighbourhoods move (Kabsch RMSD), and,
// given a ground truth, the centers' drift from it (MSE) and the error of their transforms.
#include <cstdint>
#include <limits>
#include <vector>

#include "pipeline/model/geometry.h"
#include "pipeline/model/progress.h"
#include "pipeline/model/sequence.h"
#include "pipeline/synth/ground_truth.h"
#include "pipeline/track/voxel_grid.h"
#include "pipeline/track/voxelizer.h"

namespace tvm {

// Voxels of each center's cell (inside voxels assigned to their nearest center).
std::vector<int64_t> cellVoxelCounts(const VoxelGrid& grid, const Points& centers);
// std / mean of the counts (population std); 0 for no cells or no voxels.
double dfu(const std::vector<int64_t>& counts);
// Indices of centers whose voxel is not inside (or that lie off the grid).
std::vector<int> centersOutside(const VoxelGrid& grid, const Points& centers);

struct QualityOptions {
  int pcaComponents = 10;       // components kept by the PCA compactness
  int rigidityNeighbours = 10;  // neighbourhood of the Kabsch RMSD (the center included)
  const synth::GroundTruth* truth = nullptr;  // frame f of the sequence is frame f of it
};

struct FrameQuality {
  double dfu = 0;
  int outside = 0;
  int64_t voxels = 0;
  int64_t emptyCells = 0;
  double volumeDrift = 0;     // RMS over centers of the cell-share drift against frame 0
  double kabschRmsd = 0;      // RMS over centers, motion from the previous frame (0 in frame 0)
  double groundTruthMse = 0;  // mean ‖c_i − truth(c_i^0)‖² (with a ground truth)
  // Mean over centers of the mean squared difference, over the previous frame's cell,
  // between the center's transform and the true motion (with a truth and transforms).
  double transformError = 0;
};

struct CenterQuality {
  double nearestTrajectory = 0;  // d_i, RMS distance to the nearest other trajectory
  double meanVoxels = 0;         // cell size, mean over frames
  double volumeDrift = 0;        // RMS over frames
  double kabschRmsd = 0;         // RMS over frames 1…
  int framesOutside = 0;
  double groundTruthRmse = 0;  // sqrt of the mean over frames of ‖c_i − truth(c_i^0)‖²
  double transformError = 0;   // mean over frames 1… (squared units)
};

struct SequenceQuality {
  std::vector<FrameQuality> frames;
  std::vector<CenterQuality> centers;
  double meanDfu = 0, maxDfu = 0;
  int maxOutside = 0;
  int64_t totalOutside = 0;
  int pcaComponents = 0;
  double pcaCompactness = 0;  // percent of trajectory energy beyond pcaComponents
  double irregularity = 0;    // std / mean of the centers' nearest-trajectory distances
  double volumeDrift = 0, maxVolumeDrift = 0;  // RMS over all frames and centers; worst frame
  double kabschRmsd = 0, maxKabschRmsd = 0;    // RMS over frames 1… and centers; worst frame
  double meanSpacing = 0;                      // mean nearest-center distance in frame 0
  double voxelSize = 0;
  bool hasGroundTruth = false;
  double groundTruthMse = 0, maxGroundTruthMse = 0;  // mean and worst over frames
  bool hasTransformError = false;
  double transformError = 0;  // mean over frames 1…
};

// Measures a tracked sequence on given voxels (one grid per frame). Throws Error when the
// sequence has no centers, the grid count differs from the frame count, or the truth has
// fewer frames. Throws Cancelled when `progress` returns false.
SequenceQuality measureQuality(const Sequence& sequence, const std::vector<VoxelGrid>& grids,
                               const QualityOptions& options = {}, const Progress& progress = {});
// Voxelizes (in parallel) and measures.
SequenceQuality measureQuality(const Sequence& sequence, const VoxelizerOptions& voxelizer,
                               const QualityOptions& options = {}, const Progress& progress = {});

}  // namespace tvm
