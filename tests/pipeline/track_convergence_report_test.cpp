// Which frames stopped at their iteration cap, on hand-made stats whose answer is known: the
// threshold from its closed form, the capped frames and their ranges listed by hand, and
// the same answer read back from a tracking.json written by hand.
#include "pipeline/track/convergence_report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "pipeline/model/error.h"
#include "pipeline/track/tracker.h"
#include "track_test_helpers.h"

namespace tvm {
namespace {

using ::testing::HasSubstr;

TrackingSettings capsOf(int maxIterations, int firstStep) {
  TrackingSettings s;
  s.maxIterations = maxIterations;
  s.maxIterationsFirstStep = firstStep;
  s.convergence = 0.05;
  s.beta = 1.0;
  s.restShapeWeight = 3.0;
  s.restShapeBlend = false;  // the elastic term added: the threshold depends on λ
  return s;
}

FrameStats stats(int iterations, double lastMove) {
  FrameStats s;
  s.iterations = iterations;
  s.lastMove = lastMove;
  return s;
}

TEST(TrackConvergenceReport, ThresholdInThePublishedUpdatesUnits) {
  // 0.05 voxel × (1 + β) / (1 + β + λ) = 0.05 × 2 / 5 = 0.02 voxel.
  EXPECT_DOUBLE_EQ(convergenceThreshold(capsOf(50, 200), 0.5), 0.02 * 0.5);
  TrackingSettings published = capsOf(50, 200);
  published.restShapeWeight = 0;
  EXPECT_DOUBLE_EQ(convergenceThreshold(published, 2.0), 0.05 * 2.0);
  // Blended into the shape prior, the update's denominator is the published one.
  TrackingSettings blended = capsOf(50, 200);
  blended.restShapeBlend = true;
  EXPECT_DOUBLE_EQ(convergenceThreshold(blended, 0.5), 0.05 * 0.5);
}

TEST(TrackConvergenceReport, CappedFramesAsRangesWithTheirMoves) {
  const double voxel = 0.5, threshold = 0.02 * voxel;
  std::vector<FrameStats> frames = {
      stats(300, 0.0),               // frame 0: Lloyd, not judged
      stats(200, 0.3 * voxel),       // frame 1 at its own cap
      stats(50, 0.1 * voxel),        // 2: capped
      stats(12, 0.5 * threshold),    // 3: converged early
      stats(50, 0.4 * voxel),        // 4: capped
      stats(50, 0.2 * voxel),        // 5: capped
      stats(50, 0.999 * threshold),  // 6: converged on its last allowed iteration
      stats(50, threshold)};         // 7: capped (the tracker stops only below it)
  const ConvergenceReport r = convergenceReport(frames, capsOf(50, 200), voxel);
  EXPECT_EQ(r.trackedFrames, 7);
  EXPECT_EQ(r.cappedCount, 5);
  ASSERT_EQ(r.capped.size(), 3u);
  EXPECT_EQ(r.capped[0].first, 1);
  EXPECT_EQ(r.capped[0].last, 2);
  EXPECT_EQ(r.capped[1].first, 4);
  EXPECT_EQ(r.capped[1].last, 5);
  EXPECT_EQ(r.capped[2].first, 7);
  EXPECT_EQ(r.capped[2].last, 7);
  EXPECT_DOUBLE_EQ(r.minLastMove, threshold);
  EXPECT_DOUBLE_EQ(r.maxLastMove, 0.4 * voxel);
  EXPECT_EQ(formatFrameRanges(r.capped), "1–2, 4–5, 7");

  const std::string text = describeConvergence(r);
  EXPECT_THAT(text, HasSubstr("5 of 7 tracked frames (1–2, 4–5, 7)"));
  EXPECT_THAT(text, HasSubstr("0.02–0.4 voxel"));
  EXPECT_THAT(text, HasSubstr("threshold is 0.02 voxel"));
  EXPECT_THAT(text, HasSubstr("50 per frame, 200 for frame 1"));

  const nlohmann::json json = toJson(r);
  EXPECT_EQ(json["converged"], false);
  EXPECT_EQ(json["capped_frames"], 5);
  EXPECT_EQ(json["capped_ranges"], nlohmann::json::parse("[[1,2],[4,5],[7,7]]"));
  EXPECT_DOUBLE_EQ(json["threshold_voxels"].get<double>(), 0.02);
  EXPECT_DOUBLE_EQ(json["last_move_voxels"]["max"].get<double>(), 0.4);
}

TEST(TrackConvergenceReport, FrameOneIsJudgedByItsOwnCap) {
  // 50 iterations on frame 1 is under its cap of 200; on frame 2 it is the cap.
  const std::vector<FrameStats> frames = {stats(10, 0), stats(50, 1.0), stats(50, 1.0)};
  const ConvergenceReport r = convergenceReport(frames, capsOf(50, 200), 1.0);
  ASSERT_EQ(r.capped.size(), 1u);
  EXPECT_EQ(r.capped[0].first, 2);
  EXPECT_THAT(describeConvergence(r), HasSubstr("(now 50 per frame)"));
}

TEST(TrackConvergenceReport, EveryFrameConvergedAndFramesWithoutStats) {
  // A resumed run's result has no stats (0 iterations) for the frames before the resume.
  const std::vector<FrameStats> frames = {stats(10, 0), stats(0, 0), stats(0, 0), stats(3, 1e-9)};
  const ConvergenceReport r = convergenceReport(frames, capsOf(50, 200), 1.0);
  EXPECT_TRUE(r.converged());
  EXPECT_EQ(r.trackedFrames, 1);
  EXPECT_EQ(describeConvergence(r), "");
  EXPECT_EQ(toJson(r)["capped_ranges"], nlohmann::json::array());
}

TEST(TrackConvergenceReport, ReadFromTrackingJson) {
  const TrackingSettings settings = capsOf(4, 9);
  nlohmann::json report = {{"settings", toJson(settings)}, {"voxel_size", 0.25}};
  report["frames"] = nlohmann::json::array();
  for (const auto& [iterations, move] :
       std::vector<std::pair<int, double>>{{30, 0.0}, {9, 0.2}, {4, 0.0001}, {4, 0.2}, {4, 0.3}})
    report["frames"].push_back({{"iterations", iterations}, {"last_move", move}});
  const std::optional<ConvergenceReport> r = convergenceReport(report);
  ASSERT_TRUE(r);
  EXPECT_EQ(formatFrameRanges(r->capped), "1, 3–4");
  EXPECT_DOUBLE_EQ(r->threshold, 0.02 * 0.25);
  EXPECT_DOUBLE_EQ(r->maxLastMove, 0.3);

  EXPECT_FALSE(convergenceReport(nlohmann::json::object()));  // nothing tracked yet
  report["settings"]["tracking"].erase("max_iterations");
  try {
    convergenceReport(report);
    ADD_FAILURE() << "expected a tvm::Error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("tracking.json"));
    EXPECT_THAT(e.what(), HasSubstr("max_iterations"));
  }
}

// The report judges frames by the tracker's own stop rule: on a real run every frame that
// stopped under its cap moved less than convergenceThreshold, and with no early stop possible
// every tracked frame is reported.
TEST(TrackConvergenceReport, AgreesWithTheTrackersStopRule) {
  Sequence sequence;
  for (int f = 0; f < 4; ++f) {
    Mesh torus = test::torusMesh(1.0, 0.4, 24, 12);
    torus.vertices.col(0).array() += 0.08f * static_cast<float>(f);
    sequence.frames.push_back(Frame{torus.vertices, torus.triangles, {}, {}, "", "", "", nullptr});
  }
  TrackingSettings settings;
  settings.voxelizer.resolution = 24;
  settings.sampling.centers = 20;
  settings.sampling.iterations = 10;
  settings.maxIterations = 30;
  const TrackingResult result = trackSequence(sequence, settings);
  const double threshold = convergenceThreshold(settings, result.voxelSize);
  int early = 0;
  for (size_t f = 1; f < result.frames.size(); ++f) {
    const int cap = f == 1 ? settings.maxIterationsFirstStep : settings.maxIterations;
    if (result.frames[f].iterations >= cap) continue;
    ++early;
    EXPECT_LT(result.frames[f].lastMove, threshold) << "frame " << f;
  }
  EXPECT_GT(early, 0);
  EXPECT_EQ(convergenceReport(result.frames, settings, result.voxelSize).cappedCount, 3 - early);

  settings.maxIterations = settings.maxIterationsFirstStep = 2;
  settings.convergence = 0;
  const TrackingResult capped = trackSequence(sequence, settings);
  const ConvergenceReport r = convergenceReport(capped.frames, settings, capped.voxelSize);
  EXPECT_EQ(r.cappedCount, 3);
  EXPECT_EQ(formatFrameRanges(r.capped), "1–3");
}

}  // namespace
}  // namespace tvm
