// tracking.json is built once for both writers: the frame-by-frame run (`tvm track`) and the
// all-at-once tracked copy (the workstation's Sequence > Track…) record the same keys and the
// same figures for the same tracking; an interrupted run's folder tells the loader so.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "pipeline/formats/sequence_loader.h"
#include "pipeline/model/error.h"
#include "pipeline/runs/tracked_copy.h"
#include "pipeline/runs/tracking_run.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

nlohmann::json reportIn(const fs::path& folder) {
  std::ifstream in(folder / "tracking.json");
  return nlohmann::json::parse(in);
}

// Every key path of `json` ("a/b", arrays by their first element), values left out.
std::set<std::string> keyPaths(const nlohmann::json& json, const std::string& at = "") {
  std::set<std::string> paths;
  if (json.is_object()) {
    for (const auto& [key, value] : json.items()) {
      paths.insert(at + "/" + key);
      paths.merge(keyPaths(value, at + "/" + key));
    }
  } else if (json.is_array() && !json.empty() && json.front().is_object()) {
    paths.merge(keyPaths(json.front(), at + "[]"));
  }
  return paths;
}

Sequence shortPrism(const fs::path& folder, int frames) {
  Sequence s = loadSequence(folder);
  s.frames.resize(static_cast<size_t>(frames));
  return s;
}

TrackingSettings smallSettings() {
  TrackingSettings s;
  s.voxelizer.resolution = 24;
  s.sampling.centers = 30;
  s.sampling.seed = 3;
  s.sampling.iterations = 10;
  return s;
}

TEST(RunsTrackingReport, RunAndTrackedCopyRecordTheSameKeysAndFigures) {
  TVM_REQUIRE_SHARED(prism, "prism");
  const Sequence sequence = shortPrism(prism, 5);
  const TrackingSettings settings = smallSettings();
  test::ScratchDir dir;
  const TrackingRun run =
      startTrackingRun(sequence, settings, CentersFormat::Bin, dir / "run", prism);
  const TrackedCopy copy =
      writeTrackedCopy(sequence, settings, CentersFormat::Bin, dir / "copy", prism);
  const nlohmann::json a = reportIn(run.folder), b = reportIn(copy.folder);
  EXPECT_EQ(keyPaths(a), keyPaths(b));
  EXPECT_TRUE(a["complete"].get<bool>());
  EXPECT_TRUE(b["complete"].get<bool>());
  EXPECT_EQ(a["frames_done"], 5);
  EXPECT_EQ(b["frames_done"], 5);
  // The same tracking (one on grids made frame by frame, one on all grids made first).
  for (const char* key : {"settings", "seed", "frame_count", "frame_vertices", "input",
                          "centers_format", "voxel_size", "affinity_pairs", "metrics"})
    EXPECT_EQ(a[key], b[key]) << key;
  for (size_t f = 0; f < 5; ++f) {
    EXPECT_EQ(a["frames"][f]["iterations"], b["frames"][f]["iterations"]) << f;
    EXPECT_EQ(a["frames"][f]["dfu"], b["frames"][f]["dfu"]) << f;
    EXPECT_EQ(run.result.centers[f], copy.result.centers[f]) << f;
  }
  // The per-frame time is the stages' total over the frames.
  const auto& s = a["seconds"];
  const double stages = s["voxelize"].get<double>() + s["sample"].get<double>() +
                        s["assign"].get<double>() + s["kabsch"].get<double>() +
                        s["affinity"].get<double>();
  EXPECT_NEAR(s["per_frame"].get<double>(), stages / 5, 1e-9);
}

TEST(RunsTrackingReport, AnInterruptedRunFolderNamesItselfWhenLoaded) {
  TVM_REQUIRE_SHARED(prism, "prism");
  const Sequence sequence = shortPrism(prism, 6);
  test::ScratchDir dir;
  // Cancelled once frame 2 is written: frames 0–2 have centers, 3–5 not.
  const Progress progress = [&](double, std::string_view) {
    return !fs::exists(dir / "run" / "centers" / "mesh_0002.bin");
  };
  EXPECT_THROW(
      startTrackingRun(sequence, smallSettings(), CentersFormat::Bin, dir / "run", prism, progress),
      Cancelled);
  ASSERT_EQ(readInterruptedRun(dir / "run").framesDone, 3u);
  try {
    (void)loadSequence(dir / "run");
    FAIL() << "an incomplete run loaded";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_THAT(message, HasSubstr((dir / "run").string()));
    EXPECT_THAT(message, HasSubstr("incomplete"));
    EXPECT_THAT(message, HasSubstr("3 of 6 frames"));
    EXPECT_THAT(message, HasSubstr("--resume " + (dir / "run").string()));
  }
  // Finished, it loads with every frame's centers.
  (void)resumeTrackingRun(sequence, dir / "run");
  const Sequence tracked = loadSequence(dir / "run");
  EXPECT_EQ(tracked.frameCount(), 6);
  EXPECT_EQ(tracked.centersPerFrame(), 30);
}

// Nothing to resume without a finished frame: a run cancelled before its first leaves no
// folder behind (`tvm track` then names none to --resume), and neither does a refined run
// (saved only at the end). Cancelled after it, the frames stay (above).
TEST(RunsTrackingReport, ARunCancelledBeforeItsFirstFrameLeavesNoFolder) {
  TVM_REQUIRE_SHARED(prism, "prism");
  const Sequence sequence = shortPrism(prism, 3);
  test::ScratchDir dir;
  int calls = 0;
  const Progress stopAtOnce = [&](double, std::string_view) { return ++calls < 2; };
  EXPECT_THROW(startTrackingRun(sequence, smallSettings(), CentersFormat::Bin, dir / "run", prism,
                                stopAtOnce),
               Cancelled);
  EXPECT_GE(calls, 2);
  EXPECT_FALSE(fs::exists(dir / "run"));
  TrackingSettings refined = smallSettings();
  refined.refinement = RefinementOptions{};
  calls = 0;
  EXPECT_THROW(
      trackIntoNewFolder(sequence, refined, CentersFormat::Bin, dir / "refined", prism, stopAtOnce),
      Cancelled);
  EXPECT_FALSE(fs::exists(dir / "refined"));
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

// The shared entry point of `tvm track` and the workstation: without refinement it is the
// frame-by-frame run (resumable, with its state while it goes), with refinement the copy
// saved at the end; both complete, both load with every frame's centers.
TEST(RunsTrackingReport, TrackIntoNewFolderIsTheRunOrTheRefinedCopy) {
  TVM_REQUIRE_SHARED(prism, "prism");
  const Sequence sequence = shortPrism(prism, 4);
  test::ScratchDir dir;
  bool sawState = false;
  const TrackingRun run =
      trackIntoNewFolder(sequence, smallSettings(), CentersFormat::Bin, dir / "run", prism,
                         [&](double, std::string_view) {
                           sawState = sawState || fs::exists(dir / "run" / "tracking_state.bin");
                           return true;
                         });
  EXPECT_TRUE(sawState);
  EXPECT_EQ(run.folder, dir / "run");
  EXPECT_FALSE(fs::exists(dir / "run" / "tracking_state.bin"));
  EXPECT_TRUE(reportIn(dir / "run")["complete"].get<bool>());
  EXPECT_FALSE(reportIn(dir / "run").contains("refinement_result"));
  TrackingSettings refined = smallSettings();
  refined.refinement = RefinementOptions{};
  const TrackingRun copy =
      trackIntoNewFolder(Sequence(sequence), refined, CentersFormat::Bin, dir / "refined", prism);
  EXPECT_TRUE(reportIn(dir / "refined").contains("refinement_result"));
  EXPECT_TRUE(reportIn(dir / "refined")["complete"].get<bool>());
  for (const fs::path& folder : {dir / "run", dir / "refined"}) {
    const Sequence tracked = loadSequence(folder);
    EXPECT_EQ(tracked.frameCount(), 4) << folder;
    EXPECT_TRUE(tracked.hasCenters()) << folder;
  }
  EXPECT_EQ(copy.result.centers.size(), 4u);
}

}  // namespace
}  // namespace tvm
