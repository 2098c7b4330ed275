#include "pipeline/track/frame_tracker.h"

#include <tbb/parallel_for.h>

#include <chrono>
#include <cmath>
#include <string>

#include "pipeline/geometry/kabsch.h"
#include "pipeline/model/error.h"
#include "pipeline/track/anderson_mixer.h"
#include "pipeline/track/arap_update.h"
#include "pipeline/track/voxel_components.h"

namespace tvm {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

const TrackingCheckpoint& checked(const TrackingCheckpoint& c, int K) {
  const auto fail = [](const std::string& what) { throw Error("track: cannot resume: " + what); };
  if (c.framesDone == 0) fail("the saved state has no finished frame");
  for (const Points* p : {&c.firstCenters, &c.previous, &c.beforePrevious})
    if (p->rows() != K)
      fail("the saved state has " + std::to_string(p->rows()) + " centers, expected " +
           std::to_string(K));
  if (c.lastCells.size() != static_cast<size_t>(K))
    fail("the saved state has " + std::to_string(c.lastCells.size()) + " cells, expected " +
         std::to_string(K));
  return c;
}

TrackingCheckpoint firstFrameState(const Points& firstCenters, std::vector<CellMoments> cells) {
  TrackingCheckpoint c;
  c.framesDone = 1;
  c.firstCenters = c.previous = c.beforePrevious = firstCenters;
  c.lastCells = std::move(cells);
  return c;
}

}  // namespace

FrameTracker::FrameTracker(const TrackingSettings& settings, const Points& firstCenters,
                           std::vector<CellMoments> firstCells)
    : settings_(settings),
      state_(firstFrameState(firstCenters, std::move(firstCells))),
      meanSpacing_(meanCenterSpacing(firstCenters)),
      graph_(firstCenters, meanSpacing_, settings) {
  state_.affinityFilter = graph_.filterState();
}

FrameTracker::FrameTracker(const TrackingSettings& settings, const TrackingCheckpoint& checkpoint)
    : settings_(settings),
      state_(checked(checkpoint, settings.sampling.centers)),
      meanSpacing_(meanCenterSpacing(state_.firstCenters)),
      graph_(state_.firstCenters, meanSpacing_, settings) {
  if (state_.affinityFilter.size() != static_cast<size_t>(graph_.pairCount()))
    throw Error("track: cannot resume: the saved state has " +
                std::to_string(state_.affinityFilter.size()) + " affinity pairs, expected " +
                std::to_string(graph_.pairCount()));
  graph_.restoreFilterState(state_.affinityFilter);
}

VoxelSet trackedVoxels(const VoxelGrid& grid, const TrackingSettings& settings) {
  VoxelSet voxels = voxelSetOf(grid);
  const double cell = static_cast<double>(voxels.coords.rows()) / settings.sampling.centers;
  return withoutSmallComponents(std::move(voxels),
                                static_cast<int64_t>(settings.debrisCells * cell));
}

double convergenceThreshold(const TrackingSettings& settings, double voxelSize) {
  const double threshold = settings.convergence * voxelSize;
  if (settings.restShapeBlend) return threshold;
  return threshold * (1.0 + settings.beta) / (1.0 + settings.beta + settings.restShapeWeight);
}

namespace {

Eigen::VectorXd flat(const Points& p) {
  return Eigen::Map<const Eigen::VectorXf>(p.data(), p.size()).cast<double>();
}
Points unflat(const Eigen::VectorXd& x) {
  return Eigen::Map<const Points>(x.cast<float>().eval().data(), x.size() / 3, 3);
}

}  // namespace

Points FrameTracker::relax(Points centers, IncrementalAssignment& assignment, const VoxelGrid& grid,
                           const Progress& progress, TrackedFrame& out) {
  const double threshold = convergenceThreshold(settings_, grid.spec().voxelSize);
  // Frame 1 has no motion to extrapolate: it starts a whole frame's motion away from its
  // solution, where every later frame starts about one frame's change of motion away.
  const int maxIterations =
      state_.framesDone == 1 ? settings_.maxIterationsFirstStep : settings_.maxIterations;
  TrackingSettings stepSettings = settings_;
  if (settings_.andersonDepth > 0) stepSettings.overRelaxation = 1.0;
  AndersonMixer mixer(settings_.andersonDepth);
  // The last image of a plain step, to fall back on when a mixed iterate makes things worse.
  Points accepted = centers;
  double acceptedResidual = INFINITY;
  bool mixed = false;
  for (int iteration = 0; iteration < maxIterations; ++iteration) {
    report(progress, static_cast<double>(iteration) / maxIterations, "tracking");
    auto t = Clock::now();
    assignment.update(centers);
    const auto cells = assignment.cellMeans();
    out.seconds.assign += since(t);
    t = Clock::now();
    ArapStep step = arapStep({state_.firstCenters, state_.previous, centers}, cells, graph_, grid,
                             stepSettings);
    out.seconds.kabsch += since(t);
    out.stats.iterations = iteration + 1;
    out.stats.lastMove = step.lastMove;
    out.stats.uniformityEnergy = step.uniformityEnergy;
    out.stats.smoothnessEnergy = step.smoothnessEnergy;
    if (step.lastMove < threshold) return std::move(step.next);
    const Eigen::VectorXd x = flat(centers), g = flat(step.next);
    const double residual = (g - x).norm();
    if (mixed && residual > acceptedResidual) {
      centers = accepted;  // the mixed iterate did worse than the plain step it replaced
      mixer.reset();
      mixed = false;
      continue;
    }
    accepted = std::move(step.next);
    acceptedResidual = residual;
    centers = unflat(mixer.mix(x, g));
    mixed = settings_.andersonDepth > 0;
  }
  return accepted;
}

Points FrameTracker::predicted() const {
  const Points& last = state_.previous;
  const Points& before = state_.beforePrevious;
  if (!settings_.rigidExtrapolation) return last + (last - before);
  // Each neighbourhood keeps its last rigid motion: a swinging limb keeps turning, where a
  // straight-line guess cuts the arc's chord and starts the frame behind.
  Points next(last.rows(), 3);
  tbb::parallel_for(0, centerCount(), [&](int i) {
    const RigidTransform m = kabsch(before, last, graph_.neighbours(i), graph_.weights(i));
    next.row(i) = (m.rotation * last.row(i).transpose() + m.translation).transpose();
  });
  return next;
}

TrackedFrame FrameTracker::advance(const VoxelGrid& grid, const Progress& progress) {
  const int K = centerCount();
  const size_t frame = state_.framesDone;
  TrackedFrame out;
  auto t = Clock::now();
  const VoxelSet voxels = trackedVoxels(grid, settings_);
  out.seconds.voxelize += since(t);
  t = Clock::now();
  graph_.updateWeights(state_.previous);
  out.seconds.affinity += since(t);

  const Points& previous = state_.previous;
  Points centers = predicted();
  out.stats.voxels = voxels.centers.rows();
  IncrementalAssignment assignment(voxels);
  centers = relax(std::move(centers), assignment, grid, progress, out);
  t = Clock::now();
  // The final motion of every center from the previous frame, then the affinities.
  out.transforms.resize(static_cast<size_t>(K));
  tbb::parallel_for(0, K, [&](int i) {
    out.transforms[i] = kabsch(previous, centers, graph_.neighbours(i), graph_.weights(i));
  });
  graph_.updateMotion(out.transforms, state_.lastCells);
  out.seconds.affinity += since(t);
  t = Clock::now();
  std::vector<CellMoments> cells = cellMoments(voxels, assignment.update(centers), K);
  out.seconds.assign += since(t);

  state_.framesDone = frame + 1;
  state_.beforePrevious = std::move(state_.previous);
  state_.previous = centers;
  state_.affinityFilter = graph_.filterState();
  state_.lastCells = std::move(cells);
  out.centers = std::move(centers);
  return out;
}

}  // namespace tvm
