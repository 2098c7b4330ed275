// The frame tracker's options against independent expectations: given frame-0 centers are
// kept as they are; the settings that select the update round-trip through tracking.json
// (and older reports read as the published iteration); continuing from a checkpoint equals
// tracking straight through; one update step's target against the closed form of the
// energy's minimiser, added or blended.
#include <gtest/gtest.h>

#include "pipeline/formats/sequence_loader.h"
#include "pipeline/track/affinity_graph.h"
#include "pipeline/track/arap_update.h"
#include "pipeline/track/frame_tracker.h"
#include "pipeline/track/tracker.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

TrackingSettings coarse() {
  TrackingSettings settings;
  settings.voxelizer.resolution = 40;
  settings.sampling.centers = 60;
  settings.sampling.iterations = 30;
  return settings;
}

SequenceVoxels prismVoxels(const std::filesystem::path& folder, size_t frames,
                           const TrackingSettings& settings) {
  Sequence prism = loadSequence(folder);
  prism.frames.resize(frames);
  return voxelizeSequence(prism, settings.voxelizer);
}

TEST(TrackFrameTracker, GivenFrameZeroCentersAreKeptAsTheyAre) {
  TVM_REQUIRE_SHARED(folder, "prism");
  const TrackingSettings settings = coarse();
  const SequenceVoxels voxels = prismVoxels(folder, 3, settings);
  const TrackingResult sampled = trackVoxels(voxels, settings);
  // Another sampling of the same volume (another seed), handed in.
  TrackingSettings other = settings;
  other.sampling.seed = 7;
  const Points given = trackVoxels(voxels, other).centers[0];
  TrackingHooks hooks;
  hooks.firstCenters = &given;
  const TrackingResult tracked = trackVoxels(voxels, settings, {}, hooks);
  EXPECT_EQ(tracked.centers[0], given);
  EXPECT_NE(tracked.centers[0], sampled.centers[0]);
  Points wrong = given.topRows(10);
  hooks.firstCenters = &wrong;
  EXPECT_THROW(trackVoxels(voxels, settings, {}, hooks), Error);
}

TEST(TrackFrameTracker, UpdateSettingsRoundTripAndOldReportsReadAsPublished) {
  TrackingSettings s;
  s.andersonDepth = 4;
  s.rigidExtrapolation = true;
  s.restShapeBlend = true;
  const TrackingSettings back = trackingSettingsFromJson(toJson(s));
  EXPECT_EQ(back.andersonDepth, 4);
  EXPECT_TRUE(back.rigidExtrapolation);
  EXPECT_TRUE(back.restShapeBlend);
  nlohmann::json old = toJson(TrackingSettings{});
  for (const char* key : {"anderson_depth", "rigid_extrapolation", "rest_shape_blend"})
    old["tracking"].erase(key);
  const TrackingSettings read = trackingSettingsFromJson(old);
  EXPECT_EQ(read.andersonDepth, 0);
  EXPECT_FALSE(read.rigidExtrapolation);
  EXPECT_FALSE(read.restShapeBlend);
}

TEST(TrackFrameTracker, ContinuingFromACheckpointEqualsTrackingStraightThrough) {
  TVM_REQUIRE_SHARED(folder, "prism");
  for (const bool accelerated : {false, true}) {
    TrackingSettings settings = coarse();
    settings.andersonDepth = accelerated ? 3 : 0;
    settings.rigidExtrapolation = accelerated;
    const SequenceVoxels voxels = prismVoxels(folder, 5, settings);
    std::vector<TrackingCheckpoint> checkpoints;
    TrackingHooks record;
    record.frameFinished = [&](size_t, const VoxelGrid&, const TrackingResult&,
                               const TrackingCheckpoint& c) { checkpoints.push_back(c); };
    const TrackingResult straight = trackVoxels(voxels, settings, {}, record);
    FrameTracker resumed(settings, checkpoints[2]);
    for (size_t f = 3; f < 5; ++f)
      EXPECT_EQ(resumed.advance(voxels.grids[f]).centers, straight.centers[f])
          << "frame " << f << (accelerated ? " (accelerated)" : "");
  }
}

// One center with no neighbours but itself: p is its previous position moved by the
// identity fit (the center itself), x̄ its cell's mean, r its frame-0 position.
TEST(TrackFrameTracker, OneStepMinimisesTheEnergyAddedOrBlended) {
  Points rest(1, 3), previous(1, 3), current(1, 3);
  rest << 0, 0, 0;
  previous << 1, 0, 0;
  current << 1, 0, 0;
  TrackingSettings settings;
  settings.restShapeTolerance = std::numeric_limits<double>::infinity();
  settings.overRelaxation = 1.0;
  const AffinityGraph graph(rest, 1.0, settings);
  GridSpec spec;
  spec.origin = Eigen::Vector3d(-4, -4, -4);
  spec.dims = Eigen::Vector3i(8, 8, 8);
  std::vector<std::vector<ZRun>> columns(64, std::vector<ZRun>{{0, 8}});
  const VoxelGrid grid(spec, columns);
  std::vector<CellMoments> cells(1);
  cells[0].count = 1;
  cells[0].mean = Eigen::Vector3d(1, 2, 0);
  // With one point, both Kabsch fits (previous → current for p, rest → current for r) put
  // it at its current position: p = r = (1, 0, 0), x̄ = (1, 2, 0).
  const double beta = settings.beta, lambda = settings.restShapeWeight;
  const Eigen::Vector3d p(1, 0, 0), x(1, 2, 0), r(1, 0, 0);
  settings.restShapeBlend = false;
  const ArapStep added = arapStep({rest, previous, current}, cells, graph, grid, settings);
  const Eigen::Vector3d expectAdded = (p + beta * x + lambda * r) / (1 + beta + lambda);
  EXPECT_LT((added.next.row(0).cast<double>().transpose() - expectAdded).norm(), 1e-6);
  settings.restShapeBlend = true;
  const ArapStep blended = arapStep({rest, previous, current}, cells, graph, grid, settings);
  const Eigen::Vector3d expectBlended = ((p + lambda * r) / (1 + lambda) + beta * x) / (1 + beta);
  EXPECT_LT((blended.next.row(0).cast<double>().transpose() - expectBlended).norm(), 1e-6);
  EXPECT_GT(std::abs(expectAdded.y() - expectBlended.y()), 0.1);  // the test can tell them apart
}

}  // namespace
}  // namespace tvm
