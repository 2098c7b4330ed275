// `tvm track` and `tvm inspect` as a user runs them: a tracked copy of a real sequence.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "pipeline/formats/sequence_loader.h"
#include "support/run_command.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

using test::runCommand;
using ::testing::HasSubstr;

TEST(CliTrack, WritesATrackedCopyWithTrackingJson) {
  TVM_REQUIRE_SHARED(prism, "prism");
  test::ScratchDir dir;
  const auto out = dir / "tracked";
  const auto result =
      runCommand({TVM_CLI, "track", prism.string(), "--centers", "50", "--grid", "32", "--seed",
                  "7", "--lloyd-iterations", "20", "--out", out.string(), "--quiet"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const Sequence tracked = loadSequence(out);
  ASSERT_EQ(tracked.frameCount(), 50);
  ASSERT_EQ(tracked.centersPerFrame(), 50);
  ASSERT_TRUE(tracked.frames[3].centerTransforms.has_value());
  EXPECT_EQ(tracked.frames[3].centerTransforms->size(), 50u);
  const Sequence input = loadSequence(prism);
  EXPECT_FALSE(input.hasCenters());  // the input is left alone

  std::ifstream file(out / "tracking.json");
  ASSERT_TRUE(file.good());
  const auto json = nlohmann::json::parse(file);
  EXPECT_EQ(json["seed"], 7);
  EXPECT_EQ(json["settings"]["sampling"]["centers"], 50);
  EXPECT_EQ(json["settings"]["voxelization"]["grid"], 32);
  EXPECT_EQ(json["frames"].size(), 50u);
  EXPECT_EQ(json["metrics"]["centers_outside_max"], 0);
  EXPECT_GT(json["seconds"]["wall"].get<double>(), 0.0);

  // inspect reads the tracked copy back.
  const auto inspect = runCommand({TVM_CLI, "inspect", out.string(), "--grid", "32", "--json"});
  ASSERT_EQ(inspect.exitCode, 0) << inspect.err;
  const auto report = nlohmann::json::parse(inspect.out);
  EXPECT_EQ(report["centers_per_frame"], 50);
  EXPECT_LT(report["dfu"]["mean"].get<double>(), 0.5);
}

TEST(CliTrack, RefusesAnExistingOutputAndBadOptions) {
  TVM_REQUIRE_SHARED(prism, "prism");
  test::ScratchDir dir;
  const auto exists = runCommand({TVM_CLI, "track", prism.string(), "--out", dir.path().string()});
  EXPECT_EQ(exists.exitCode, 1);
  EXPECT_THAT(exists.err, HasSubstr("already exists"));
  const auto inside = runCommand(
      {TVM_CLI, "track", prism.string(), "--inside", "maybe", "--out", (dir / "x").string()});
  EXPECT_EQ(inside.exitCode, 1);
  EXPECT_THAT(inside.err, HasSubstr("maybe"));
  const auto untracked = runCommand({TVM_CLI, "inspect", prism.string(), "--grid", "16"});
  EXPECT_EQ(untracked.exitCode, 1);
  EXPECT_THAT(untracked.err, HasSubstr("no centers"));
}

}  // namespace
}  // namespace tvm
