#include "pipeline/track/tracker.h"

#include <tbb/parallel_for.h>

#include <chrono>
#include <cmath>

#include "pipeline/edit/kabsch.h"
#include "pipeline/model/error.h"
#include "pipeline/track/affinity_graph.h"
#include "pipeline/track/lloyd_sampling.h"
#include "pipeline/track/voxel_cells.h"

namespace tvm {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

Progress subRange(const Progress& progress, double from, double to) {
  if (!progress) return {};
  return [=](double f, std::string_view stage) { return progress(from + (to - from) * f, stage); };
}

}  // namespace

TrackingResult trackVoxels(const SequenceVoxels& voxels, const TrackingSettings& settings,
                           const Progress& progress) {
  const size_t frameCount = voxels.grids.size();
  if (frameCount == 0) throw Error("track: the sequence has no frames");
  TrackingResult result;
  result.insideTest = voxels.testUsed;
  result.voxelSize = voxels.voxelSize;
  result.frames.resize(frameCount);
  result.centers.resize(frameCount);
  result.transforms.resize(frameCount);
  const int K = settings.sampling.centers;

  auto t = Clock::now();
  VoxelSet previousVoxels = voxelSetOf(voxels.grids[0]);
  const LloydResult first =
      lloydSample(previousVoxels, settings.sampling, subRange(progress, 0, 0.1));
  result.seconds.sample += since(t);
  result.centers[0] = first.centers;
  result.transforms[0].assign(static_cast<size_t>(K), RigidTransform{});
  result.frames[0].iterations = first.iterations;
  result.frames[0].uniformityEnergy = first.uniformityEnergy;
  result.frames[0].voxels = previousVoxels.centers.rows();

  t = Clock::now();
  result.meanSpacing = meanCenterSpacing(first.centers);
  AffinityGraph graph(first.centers, result.meanSpacing, settings);
  result.affinityPairs = graph.pairCount();
  std::vector<CellMoments> previousCells = cellMoments(previousVoxels, first.cell, K);
  result.seconds.affinity += since(t);

  for (size_t f = 1; f < frameCount; ++f) {
    report(progress, 0.1 + 0.9 * static_cast<double>(f - 1) / (frameCount - 1), "tracking");
    const Points& previous = result.centers[f - 1];
    const Points& beforeThat = result.centers[f >= 2 ? f - 2 : f - 1];
    t = Clock::now();
    const VoxelSet current = voxelSetOf(voxels.grids[f]);
    graph.updateWeights(previous);
    result.seconds.affinity += since(t);

    Points centers = previous + (previous - beforeThat);  // linear extrapolation
    std::vector<RigidTransform> transforms(static_cast<size_t>(K));
    FrameStats& stats = result.frames[f];
    stats.voxels = current.centers.rows();
    const double threshold = settings.convergence * current.spec.voxelSize;
    IncrementalAssignment assignment(current.centers);
    for (int iteration = 0; iteration < settings.maxIterations; ++iteration) {
      t = Clock::now();
      const auto& nearest = assignment.update(centers);
      const auto cells = cellMoments(current, nearest, K, false);
      result.seconds.assign += since(t);

      t = Clock::now();
      Points next(K, 3);
      std::vector<double> move(static_cast<size_t>(K)), eu(static_cast<size_t>(K)),
          es(static_cast<size_t>(K));
      tbb::parallel_for(0, K, [&](int i) {
        const auto rows = graph.neighbours(i);
        const auto weights = graph.weights(i);
        transforms[i] = kabsch(previous, centers, rows, weights);
        const Eigen::Vector3d c = centers.row(i).cast<double>().transpose();
        const Eigen::Vector3d p =
            (transforms[i].rotation * previous.row(i).transpose() + transforms[i].translation)
                .cast<double>();
        // An empty cell has no data term: the center follows its neighbours.
        const Eigen::Vector3d x = cells[i].count > 0 ? cells[i].mean : p;
        const Eigen::Vector3d target = (p + settings.beta * x) / (1.0 + settings.beta);
        const Eigen::Vector3d updated = c + settings.overRelaxation * (target - c);
        next.row(i) = updated.cast<float>().transpose();
        move[i] = (updated - c).norm();
        eu[i] = 0.5 * (c - x).squaredNorm();
        es[i] = 0.5 * (c - p).squaredNorm();
      });
      centers = next;
      result.seconds.kabsch += since(t);
      // Summed in center order, so the figures do not depend on scheduling.
      stats.iterations = iteration + 1;
      stats.lastMove = 0;
      stats.uniformityEnergy = stats.smoothnessEnergy = 0;
      for (int i = 0; i < K; ++i) {
        stats.lastMove = std::max(stats.lastMove, move[i]);
        stats.uniformityEnergy += eu[i];
        stats.smoothnessEnergy += es[i];
      }
      if (stats.lastMove < threshold) break;
    }

    t = Clock::now();
    // The final motion of every center from the previous frame, then the affinities.
    tbb::parallel_for(0, K, [&](int i) {
      transforms[i] = kabsch(previous, centers, graph.neighbours(i), graph.weights(i));
    });
    graph.updateMotion(transforms, previousCells);
    previousCells = cellMoments(current, assignment.update(centers), K);
    result.seconds.affinity += since(t);
    result.centers[f] = std::move(centers);
    result.transforms[f] = std::move(transforms);
  }
  report(progress, 1.0, "tracking");
  return result;
}

TrackingResult trackSequence(const Sequence& sequence, const TrackingSettings& settings,
                             const Progress& progress) {
  if (sequence.frames.empty()) throw Error("track: the sequence has no frames");
  const auto t = Clock::now();
  const SequenceVoxels voxels =
      voxelizeSequence(sequence, settings.voxelizer, subRange(progress, 0, 0.4));
  const double voxelizeSeconds = since(t);
  TrackingResult result = trackVoxels(voxels, settings, subRange(progress, 0.4, 1.0));
  result.seconds.voxelize = voxelizeSeconds;
  return result;
}

}  // namespace tvm
