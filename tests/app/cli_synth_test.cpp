// `tvm synth` as a user runs it: a real process writing a real folder.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/run_command.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

namespace fs = std::filesystem;
using test::runCommand;
using ::testing::HasSubstr;

TEST(CliSynth, WritesThePublishedLayoutWithGroundTruth) {
  test::ScratchDir scratch;
  const fs::path out = scratch / "touch";
  const auto result = runCommand({TVM_CLI,        "synth",   out.string(), "--clip",  "touch",
                                  "--frames",     "4",       "--vertices", "2000",    "--centers",
                                  "50",           "--fps",   "25",         "--seed",  "3",
                                  "--open-floor", "--holes", "2",          "--noise", "0.001"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_THAT(result.out, HasSubstr("4 frames"));
  EXPECT_THAT(result.out, HasSubstr("50 centers"));
  for (const char* file : {"meshes/mesh_0000.obj", "meshes/mesh_0003.obj", "centers/mesh_0003.bin",
                           "settings.xml", "ground_truth/bones.json", "ground_truth/synth.json"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
  EXPECT_FALSE(fs::exists(out / "meshes/mesh_0004.obj"));
  EXPECT_THAT(test::fileBytes(out / "settings.xml"), HasSubstr("25"));
  const auto synth = nlohmann::json::parse(test::fileBytes(out / "ground_truth/synth.json"));
  EXPECT_EQ(synth.at("clip"), "touch");
  EXPECT_EQ(synth.at("seed"), 3);
  EXPECT_EQ(synth.at("holes"), 2);
  EXPECT_EQ(synth.at("openFloor"), true);
  const auto bones = nlohmann::json::parse(test::fileBytes(out / "ground_truth/bones.json"));
  EXPECT_EQ(bones.at("bones").size(), 16u);
  EXPECT_EQ(bones.at("frames").size(), 4u);

  // The loader reads it back.
  const auto info = runCommand({TVM_CLI, "info", out.string()});
  EXPECT_EQ(info.exitCode, 0) << info.err;

  // Same arguments, same bytes.
  const fs::path again = scratch / "again";
  ASSERT_EQ(
      runCommand(
          {TVM_CLI,      "synth",        again.string(), "--clip", "touch",   "--frames", "4",
           "--vertices", "2000",         "--centers",    "50",     "--fps",   "25",       "--seed",
           "3",          "--open-floor", "--holes",      "2",      "--noise", "0.001"})
          .exitCode,
      0);
  for (const char* file : {"meshes/mesh_0002.obj", "centers/mesh_0002.bin",
                           "ground_truth/bones.json", "ground_truth/synth.json"})
    EXPECT_EQ(test::fileBytes(out / file), test::fileBytes(again / file)) << file;
}

TEST(CliSynth, CaptureModeTurnsEveryDefectOnAndGivenOptionsWin) {
  test::ScratchDir scratch;
  const fs::path out = scratch / "capture";
  const std::vector<std::string> args = {
      TVM_CLI,     "synth", out.string(), "--capture", "--frames", "3", "--vertices",   "3000",
      "--centers", "60",    "--seed",     "4",         "--debris", "5", "--degenerate", "6"};
  const auto result = runCommand(args);
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_THAT(result.out, HasSubstr("a ball"));
  const auto synth = nlohmann::json::parse(test::fileBytes(out / "ground_truth/synth.json"));
  EXPECT_EQ(synth.at("ball"), true);
  EXPECT_EQ(synth.at("openFloor"), true);
  EXPECT_EQ(synth.at("debris"), 5);               // given
  EXPECT_EQ(synth.at("degenerateTriangles"), 6);  // given
  EXPECT_EQ(synth.at("nonManifoldEdges"), 3);     // the preset's
  EXPECT_GT(synth.at("headCap").get<double>(), 0);
  EXPECT_GT(synth.at("occlusion").get<double>(), 0);
  const auto prop = nlohmann::json::parse(test::fileBytes(out / "ground_truth/prop.json"));
  EXPECT_EQ(prop.at("frames").size(), 3u);

  // What `tvm info` reports of it.
  const auto info = runCommand({TVM_CLI, "info", out.string(), "--json"});
  ASSERT_EQ(info.exitCode, 0) << info.err;
  const auto j = nlohmann::json::parse(info.out);
  EXPECT_EQ(j.at("non_manifold_edges").at("min"), 3);
  EXPECT_EQ(j.at("non_manifold_edges").at("max"), 3);
  EXPECT_EQ(j.at("degenerate_triangles").at("min"), 6);
  EXPECT_EQ(j.at("degenerate_triangles").at("max"), 6);
  EXPECT_GE(j.at("components").at("min").get<int>(), 1 + 5);
  EXPECT_GT(j.at("boundary_edges").at("min").get<int>(), 100);
  EXPECT_EQ(j.at("centers_per_frame"), 60);

  // Same arguments, same bytes; --no-ball takes the ball (and its file) away.
  const fs::path again = scratch / "again";
  auto second = args;
  second[2] = again.string();
  ASSERT_EQ(runCommand(second).exitCode, 0);
  for (const char* file : {"meshes/mesh_0001.obj", "centers/mesh_0001.bin",
                           "ground_truth/prop.json", "ground_truth/synth.json"})
    EXPECT_EQ(test::fileBytes(out / file), test::fileBytes(again / file)) << file;
  const fs::path noBall = scratch / "no-ball";
  auto third = args;
  third[2] = noBall.string();
  third.push_back("--no-ball");
  ASSERT_EQ(runCommand(third).exitCode, 0);
  EXPECT_FALSE(fs::exists(noBall / "ground_truth/prop.json"));
}

TEST(CliSynth, RefusesToOverwriteWithoutForce) {
  test::ScratchDir scratch;
  const fs::path out = scratch / "walk";
  const std::vector<std::string> args = {TVM_CLI, "synth",      out.string(), "--frames",
                                         "2",     "--vertices", "1000"};
  ASSERT_EQ(runCommand(args).exitCode, 0);
  const auto second = runCommand(args);
  EXPECT_EQ(second.exitCode, 1);
  EXPECT_THAT(second.err, HasSubstr("already exists"));
  auto forced = args;
  forced.push_back("--force");
  EXPECT_EQ(runCommand(forced).exitCode, 0);
}

TEST(CliSynth, ReportsBadArguments) {
  test::ScratchDir scratch;
  const auto clip = runCommand({TVM_CLI, "synth", (scratch / "x").string(), "--clip", "dance"});
  EXPECT_EQ(clip.exitCode, 1);
  EXPECT_THAT(clip.err, HasSubstr("unknown clip 'dance'"));
  EXPECT_FALSE(fs::exists(scratch / "x"));
  const auto frames = runCommand({TVM_CLI, "synth", (scratch / "y").string(), "--frames", "0"});
  EXPECT_EQ(frames.exitCode, 1);
  EXPECT_THAT(frames.err, HasSubstr("--frames"));
  // A usage error (CLI11 picks the code).
  EXPECT_NE(runCommand({TVM_CLI, "synth", (scratch / "z").string(), "--frames", "many"}).exitCode,
            0);
}

}  // namespace
}  // namespace tvm
