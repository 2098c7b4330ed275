#include "pipeline/track/tracker.h"

#include <tbb/parallel_for.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <string>

#include "pipeline/edit/kabsch.h"
#include "pipeline/model/error.h"
#include "pipeline/track/affinity_graph.h"
#include "pipeline/track/lloyd_sampling.h"

namespace tvm {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

struct GridSource {
  size_t frameCount;
  std::function<VoxelGrid(size_t)> grid;
  std::function<InsideTest(size_t)> test;
};

void checkCheckpoint(const TrackingCheckpoint& c, size_t frameCount, int K) {
  const auto fail = [](const std::string& what) { throw Error("track: cannot resume: " + what); };
  if (c.framesDone == 0 || c.framesDone > frameCount)
    fail(std::to_string(c.framesDone) + " finished frames for a sequence of " +
         std::to_string(frameCount));
  for (const Points* p : {&c.firstCenters, &c.previous, &c.beforePrevious})
    if (p->rows() != K)
      fail("the saved state has " + std::to_string(p->rows()) + " centers, expected " +
           std::to_string(K));
  if (c.lastCells.size() != static_cast<size_t>(K))
    fail("the saved state has " + std::to_string(c.lastCells.size()) + " cells, expected " +
         std::to_string(K));
}

// Whether point p lies in an inside voxel of `grid`.
bool insideGrid(const VoxelGrid& grid, const Eigen::Vector3d& p) {
  const GridSpec& s = grid.spec();
  const Eigen::Vector3d f = ((p - s.origin) / s.voxelSize).array().floor();
  if ((f.array() < 0).any() || (f.array() >= s.dims.cast<double>().array()).any()) return false;
  return grid.inside(static_cast<int>(f.x()), static_cast<int>(f.y()), static_cast<int>(f.z()));
}

TrackingResult track(const GridSource& source, const TrackingSettings& settings,
                     const Progress& progress, const TrackingHooks& hooks) {
  const size_t frameCount = source.frameCount;
  if (frameCount == 0) throw Error("track: the sequence has no frames");
  const int K = settings.sampling.centers;
  TrackingResult result;
  result.insideTest.resize(frameCount);
  result.frames.resize(frameCount);
  result.centers.resize(frameCount);
  result.transforms.resize(frameCount);
  const auto frameProgress = [&](size_t f, double within, std::string_view stage) {
    // Frame 0 (voxelizing and sampling) counts as a tenth of the run.
    const double share = frameCount > 1 ? 0.9 / static_cast<double>(frameCount - 1) : 0.0;
    report(progress, f == 0 ? 0.1 * within : 0.1 + share * (static_cast<double>(f - 1) + within),
           stage);
  };

  TrackingCheckpoint checkpoint;
  std::vector<CellMoments> previousCells;
  std::unique_ptr<AffinityGraph> graph;
  size_t first = 1;
  if (hooks.resume) {
    checkpoint = *hooks.resume;
    checkCheckpoint(checkpoint, frameCount, K);
    first = checkpoint.framesDone;
    result.centers[0] = checkpoint.firstCenters;
    result.centers[first - 1] = checkpoint.previous;
    if (first >= 2) result.centers[first - 2] = checkpoint.beforePrevious;
    result.meanSpacing = meanCenterSpacing(checkpoint.firstCenters);
    graph = std::make_unique<AffinityGraph>(checkpoint.firstCenters, result.meanSpacing, settings);
    if (checkpoint.affinityFilter.size() != static_cast<size_t>(graph->pairCount()))
      throw Error("track: cannot resume: the saved state has " +
                  std::to_string(checkpoint.affinityFilter.size()) + " affinity pairs, expected " +
                  std::to_string(graph->pairCount()));
    graph->restoreFilterState(checkpoint.affinityFilter);
    previousCells = checkpoint.lastCells;
  } else {
    frameProgress(0, 0.0, "voxelizing");
    auto t = Clock::now();
    const VoxelGrid grid = source.grid(0);
    result.insideTest[0] = source.test(0);
    result.seconds.voxelize += since(t);
    result.voxelSize = grid.spec().voxelSize;
    t = Clock::now();
    const VoxelSet voxels = voxelSetOf(grid);
    const LloydResult sampled =
        lloydSample(voxels, settings.sampling, [&](double f, std::string_view stage) {
          frameProgress(0, f, stage);
          return true;
        });
    result.seconds.sample += since(t);
    result.centers[0] = sampled.centers;
    result.transforms[0].assign(static_cast<size_t>(K), RigidTransform{});
    result.frames[0].iterations = sampled.iterations;
    result.frames[0].uniformityEnergy = sampled.uniformityEnergy;
    result.frames[0].voxels = voxels.centers.rows();

    t = Clock::now();
    result.meanSpacing = meanCenterSpacing(sampled.centers);
    graph = std::make_unique<AffinityGraph>(sampled.centers, result.meanSpacing, settings);
    previousCells = cellMoments(voxels, sampled.cell, K);
    result.seconds.affinity += since(t);
    checkpoint.framesDone = 1;
    checkpoint.firstCenters = checkpoint.previous = checkpoint.beforePrevious = sampled.centers;
    checkpoint.affinityFilter = graph->filterState();
    checkpoint.lastCells = previousCells;
    if (hooks.frameFinished) hooks.frameFinished(0, grid, result, checkpoint);
  }
  result.affinityPairs = graph->pairCount();

  for (size_t f = first; f < frameCount; ++f) {
    frameProgress(f, 0.0, "tracking");
    const Points& previous = result.centers[f - 1];
    const Points& rest = result.centers[0];  // the rest shape of the elastic term
    const Points& beforeThat = result.centers[f >= 2 ? f - 2 : f - 1];
    auto t = Clock::now();
    const VoxelGrid grid = source.grid(f);
    result.insideTest[f] = source.test(f);
    if (result.voxelSize == 0) result.voxelSize = grid.spec().voxelSize;
    const VoxelSet current = voxelSetOf(grid);
    result.seconds.voxelize += since(t);
    t = Clock::now();
    graph->updateWeights(previous);
    result.seconds.affinity += since(t);

    Points centers = previous + (previous - beforeThat);  // linear extrapolation
    std::vector<RigidTransform> transforms(static_cast<size_t>(K));
    FrameStats& stats = result.frames[f];
    stats.voxels = current.centers.rows();
    // The elastic term adds to the update's denominator, so the same move means a larger
    // energy gradient: stop on the gradient, in the published update's units (1 + β), or
    // frames stop earlier, short of their minimum (on pent λ = 3 left frame 1 2.8° behind).
    const double threshold = settings.convergence * current.spec.voxelSize * (1.0 + settings.beta) /
                             (1.0 + settings.beta + settings.restShapeWeight);
    IncrementalAssignment assignment(current);
    // Frame 1 has no motion to extrapolate: it starts a whole frame's motion away from its
    // solution, where every later frame starts about one frame's change of motion away.
    const int maxIterations = f == 1 ? settings.maxIterationsFirstStep : settings.maxIterations;
    for (int iteration = 0; iteration < maxIterations; ++iteration) {
      frameProgress(f, static_cast<double>(iteration) / maxIterations, "tracking");
      t = Clock::now();
      assignment.update(centers);
      const auto cells = assignment.cellMeans();
      result.seconds.assign += since(t);

      t = Clock::now();
      Points next(K, 3);
      std::vector<double> move(static_cast<size_t>(K)), eu(static_cast<size_t>(K)),
          es(static_cast<size_t>(K));
      tbb::parallel_for(0, K, [&](int i) {
        const auto rows = graph->neighbours(i);
        const auto weights = graph->weights(i);
        transforms[i] = kabsch(previous, centers, rows, weights);
        const Eigen::Vector3d c = centers.row(i).cast<double>().transpose();
        const Eigen::Vector3d p =
            (transforms[i].rotation * previous.row(i).transpose() + transforms[i].translation)
                .cast<double>();
        // An empty cell has no data term: the center follows its neighbours.
        const Eigen::Vector3d x = cells[i].count > 0 ? cells[i].mean : p;
        // The elastic term's target: frame 0's center moved by its neighbourhood's rigid fit
        // from frame 0 to now.
        // Where that target is outside the volume, the volume changed there (a hole opened,
        // parts merged or split) and frame 0's shape no longer holds: the term is dropped
        // for this center and step, leaving it to the published terms.
        double lambda = settings.restShapeWeight;
        Eigen::Vector3d r = Eigen::Vector3d::Zero();
        if (lambda > 0) {
          const RigidTransform fromRest = kabsch(rest, centers, rows, weights);
          r = (fromRest.rotation * rest.row(i).transpose() + fromRest.translation).cast<double>();
          const double tolerance = settings.restShapeTolerance * current.spec.voxelSize;
          if (!insideGrid(grid, r)) {
            lambda = 0;
          } else if (std::isfinite(tolerance)) {
            // Held where the neighbourhood kept frame 0's shape, let go where it deforms.
            double residual = 0, total = 0;
            for (size_t n = 0; n < rows.size(); ++n) {
              const Eigen::Vector3f moved =
                  fromRest.rotation * rest.row(rows[n]).transpose() + fromRest.translation;
              residual += weights[n] * (moved - centers.row(rows[n]).transpose()).squaredNorm();
              total += weights[n];
            }
            if (total > 0) lambda *= std::exp(-residual / total / (tolerance * tolerance));
          }
        }
        // The minimiser of ½‖c − p‖² + ½β‖c − x̄‖² + ½λ‖c − r‖² with p, x̄ and r held.
        const Eigen::Vector3d target =
            (p + settings.beta * x + lambda * r) / (1.0 + settings.beta + lambda);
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
      transforms[i] = kabsch(previous, centers, graph->neighbours(i), graph->weights(i));
    });
    graph->updateMotion(transforms, previousCells);
    result.seconds.affinity += since(t);
    t = Clock::now();
    previousCells = cellMoments(current, assignment.update(centers), K);
    result.seconds.assign += since(t);
    result.centers[f] = std::move(centers);
    result.transforms[f] = std::move(transforms);
    checkpoint.framesDone = f + 1;
    checkpoint.beforePrevious = result.centers[f - 1];
    checkpoint.previous = result.centers[f];
    checkpoint.affinityFilter = graph->filterState();
    checkpoint.lastCells = previousCells;
    if (hooks.frameFinished) hooks.frameFinished(f, grid, result, checkpoint);
  }
  report(progress, 1.0, "tracking");
  return result;
}

}  // namespace

TrackingResult trackFrames(const FrameVoxelizer& voxelizer, const TrackingSettings& settings,
                           const Progress& progress, const TrackingHooks& hooks) {
  const GridSource source{voxelizer.frameCount(), [&](size_t f) { return voxelizer.voxelize(f); },
                          [&](size_t f) { return voxelizer.testFor(f); }};
  return track(source, settings, progress, hooks);
}

TrackingResult trackVoxels(const SequenceVoxels& voxels, const TrackingSettings& settings,
                           const Progress& progress) {
  const GridSource source{voxels.grids.size(), [&](size_t f) { return voxels.grids[f]; },
                          [&](size_t f) { return voxels.testUsed[f]; }};
  TrackingResult result = track(source, settings, progress, {});
  result.seconds.voxelize = 0;  // done before
  return result;
}

TrackingResult trackSequence(const Sequence& sequence, const TrackingSettings& settings,
                             const Progress& progress) {
  if (sequence.frames.empty()) throw Error("track: the sequence has no frames");
  const FrameVoxelizer voxelizer(sequence, settings.voxelizer);
  return trackFrames(voxelizer, settings, progress);
}

}  // namespace tvm
