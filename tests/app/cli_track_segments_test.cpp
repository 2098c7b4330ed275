// `tvm track --segments N` as a user (or a farm node) runs it: worker processes per segment,
// stitched into one tracked copy whose seams are recorded.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "pipeline/formats/sequence_loader.h"
#include "support/run_command.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

namespace fs = std::filesystem;
using test::runCommand;
using ::testing::HasSubstr;

nlohmann::json json(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

const std::vector<std::string> kTrack = {
    "--centers",        "40", "--grid", "40", "--lloyd-iterations", "30",
    "--max-iterations", "10", "--quiet"};

std::vector<std::string> track(const fs::path& input, const fs::path& out,
                               std::vector<std::string> extra) {
  std::vector<std::string> args = {TVM_CLI, "track", input.string(), "--out", out.string()};
  args.insert(args.end(), kTrack.begin(), kTrack.end());
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

TEST(CliTrackSegments, StitchesWorkersAndEqualsSegmentBySegmentRuns) {
  test::ScratchDir dir;
  const fs::path seq = dir / "walk";
  ASSERT_EQ(runCommand({TVM_CLI, "synth", seq.string(), "--clip", "walk", "--frames", "20",
                        "--vertices", "1500"})
                .exitCode,
            0);
  const fs::path together = dir / "together";
  const auto run =
      runCommand(track(seq, together, {"--segments", "2", "--overlap", "3", "--workers", "2"}));
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("seam 0 (frames 10–12)"));
  EXPECT_FALSE(fs::exists(dir / "together.segments"));  // removed once stitched
  const Sequence stitched = loadSequence(together);
  ASSERT_EQ(stitched.frameCount(), 20);
  ASSERT_EQ(stitched.centersPerFrame(), 40);
  const nlohmann::json report = json(together / "tracking.json");
  EXPECT_TRUE(report["complete"].get<bool>());
  EXPECT_EQ(report["frames"].size(), 20u);
  ASSERT_EQ(report["segments"]["seams"].size(), 1u);
  EXPECT_EQ(report["segments"]["ranges"][1]["first"], 10);
  EXPECT_EQ(report["segments"]["ranges"][0]["end"], 13);
  EXPECT_GT(report["segments"]["ranges"][1]["cpu_seconds"].get<double>(), 0.0);
  const auto& seam = report["segments"]["seams"][0];
  EXPECT_LE(seam["seam_jump_max_voxels"].get<double>(),
            seam["switch_jump_max_voxels"].get<double>());

  // A farm's way: each segment on its own (in any order), then the stitch: the same files.
  const fs::path apart = dir / "apart";
  for (const char* k : {"1", "0"}) {
    const auto worker = runCommand(
        track(seq, apart, {"--segments", "2", "--overlap", "3", "--segment", k, "--threads", "1"}));
    ASSERT_EQ(worker.exitCode, 0) << worker.err;
    EXPECT_THAT(worker.out, HasSubstr("segment " + std::string(k)));
  }
  EXPECT_TRUE(fs::exists(dir / "apart.segments" / "segment_1" / "tracking.json"));
  const auto stitch = runCommand(track(seq, apart, {"--segments", "2", "--overlap", "3"}));
  ASSERT_EQ(stitch.exitCode, 0) << stitch.err;
  for (const auto& entry : fs::directory_iterator(together / "centers")) {
    const fs::path other = apart / "centers" / entry.path().filename();
    EXPECT_EQ(test::fileBytes(entry.path()), test::fileBytes(other)) << entry.path().filename();
  }
}

TEST(CliTrackSegments, RefusesTooManySegmentsAndAWorkerWithoutOut) {
  test::ScratchDir dir;
  const fs::path seq = dir / "idle";
  ASSERT_EQ(
      runCommand({TVM_CLI, "synth", seq.string(), "--frames", "8", "--vertices", "800"}).exitCode,
      0);
  const auto many = runCommand(track(seq, dir / "o", {"--segments", "4", "--overlap", "2"}));
  EXPECT_EQ(many.exitCode, 1);
  EXPECT_THAT(many.err, HasSubstr("too few for 4 segments"));
  const auto worker =
      runCommand({TVM_CLI, "track", seq.string(), "--segments", "2", "--segment", "0"});
  EXPECT_EQ(worker.exitCode, 1);
  EXPECT_THAT(worker.err, HasSubstr("--segment needs the --out"));
  const auto resume = runCommand(
      {TVM_CLI, "track", seq.string(), "--segments", "2", "--resume", (dir / "o").string()});
  EXPECT_EQ(resume.exitCode, 1);
  EXPECT_THAT(resume.err, HasSubstr("--segments cannot be used with --resume"));
}

}  // namespace
}  // namespace tvm
