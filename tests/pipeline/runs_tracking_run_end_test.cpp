// A tracking run stopped at the steps of its end — after its last frame's state, or after
// removing that state but before the final report — resumes to the uninterrupted run's
// tracking.json (timings aside) and files, with frame 0's voxel size (the kill harness found
// both: a resume with no frame left to track recorded voxel size 0, and a complete run could
// keep its stale state).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "pipeline/formats/sequence_loader.h"
#include "pipeline/model/error.h"
#include "pipeline/runs/tracking_run.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

namespace fs = std::filesystem;

nlohmann::json reportWithoutTimings(const fs::path& folder) {
  std::ifstream in(folder / "tracking.json");
  nlohmann::json json = nlohmann::json::parse(in);
  json.erase("seconds");
  return json;
}

void expectSameFiles(const fs::path& found, const fs::path& expected) {
  size_t files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(expected)) {
    if (!entry.is_regular_file() || entry.path().filename() == "tracking.json") continue;
    const fs::path relative = fs::relative(entry.path(), expected);
    EXPECT_EQ(test::fileBytes(found / relative), test::fileBytes(entry.path()))
        << (found / relative);
    ++files;
  }
  size_t foundFiles = 0;
  for (const auto& entry : fs::recursive_directory_iterator(found))
    if (entry.is_regular_file() && entry.path().filename() != "tracking.json") ++foundFiles;
  EXPECT_EQ(foundFiles, files) << found << ": other files than " << expected;
}

TEST(RunsTrackingRunEnd, ResumesFromTheLastStateOrFromTheWrittenFrames) {
  TVM_REQUIRE_SHARED(prism, "prism");
  Sequence sequence = loadSequence(prism);
  sequence.frames.resize(5);
  TrackingSettings settings;
  settings.voxelizer.resolution = 24;
  settings.sampling.centers = 30;
  settings.sampling.seed = 3;
  settings.sampling.iterations = 10;
  test::ScratchDir dir;
  startTrackingRun(sequence, settings, CentersFormat::Bin, dir / "whole", prism);
  const nlohmann::json whole = reportWithoutTimings(dir / "whole");
  ASSERT_GT(whole["voxel_size"].get<double>(), 0.0);

  // Stopped at the first progress report after the last frame's files (and state) are there.
  const Progress stopAtTheEnd = [&](double, std::string_view) {
    return !fs::exists(dir / "ended" / "centers" / "mesh_0004.bin");
  };
  EXPECT_THROW(
      startTrackingRun(sequence, settings, CentersFormat::Bin, dir / "ended", prism, stopAtTheEnd),
      Cancelled);
  ASSERT_TRUE(fs::exists(dir / "ended" / "tracking_state.bin"));
  ASSERT_EQ(readInterruptedRun(dir / "ended").framesDone, 5u);
  // The same, then killed after removing the state: every frame written, no state.
  fs::copy(dir / "ended", dir / "unstated", fs::copy_options::recursive);
  fs::remove(dir / "unstated" / "tracking_state.bin");

  const TrackingRun fromState = resumeTrackingRun(sequence, dir / "ended");
  EXPECT_EQ(fromState.result.voxelSize, whole["voxel_size"].get<double>());
  EXPECT_EQ(reportWithoutTimings(dir / "ended"), whole);
  EXPECT_FALSE(fs::exists(dir / "ended" / "tracking_state.bin"));
  expectSameFiles(dir / "ended", dir / "whole");

  (void)resumeTrackingRun(sequence, dir / "unstated");
  EXPECT_EQ(reportWithoutTimings(dir / "unstated"), whole);
  expectSameFiles(dir / "unstated", dir / "whole");
}

}  // namespace
}  // namespace tvm
