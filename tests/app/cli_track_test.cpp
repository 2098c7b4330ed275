// `tvm track` and `tvm inspect` as a user runs them: a tracked copy of a real sequence.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "app/rod_sequence.h"
#include "pipeline/formats/sequence_loader.h"
#include "pipeline/track/tracking_settings.h"
#include "support/run_command.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

using test::runCommand;
namespace fs = std::filesystem;
using ::testing::ContainsRegex;
using ::testing::HasSubstr;
using ::testing::Not;

TEST(CliTrack, WritesATrackedCopyWithTrackingJson) {
  TVM_REQUIRE_SHARED(prism, "prism");
  test::ScratchDir dir;
  const auto out = dir / "tracked";
  const auto result =
      runCommand({TVM_CLI, "track", prism.string(), "--centers", "50", "--grid", "32", "--seed",
                  "7", "--lloyd-iterations", "20", "--max-iterations-first", "3", "--rest-weight",
                  "2.5", "--out", out.string(), "--quiet"});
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
  // Frame 1 ran under its own cap, the others under the general one.
  EXPECT_EQ(json["settings"]["tracking"]["max_iterations_first_step"], 3);
  EXPECT_LE(json["frames"][1]["iterations"].get<int>(), 3);
  // The elastic term's weight is recorded (the default is another value).
  EXPECT_EQ(json["settings"]["tracking"]["rest_shape_weight"], 2.5);
  EXPECT_NE(TrackingSettings{}.restShapeWeight, 2.5);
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

// The first `count` frames of a published sequence, copied as a sequence of their own.
fs::path shortCopy(const fs::path& source, const fs::path& target, size_t count) {
  fs::create_directories(target / "meshes");
  std::vector<fs::path> meshes;
  for (const auto& entry : fs::directory_iterator(source / "meshes"))
    meshes.push_back(entry.path());
  std::sort(meshes.begin(), meshes.end());
  for (size_t f = 0; f < count && f < meshes.size(); ++f)
    fs::copy_file(meshes[f], target / "meshes" / meshes[f].filename());
  return target;
}

nlohmann::json report(const fs::path& folder) {
  std::ifstream in(folder / "tracking.json");
  return nlohmann::json::parse(in);
}

size_t filesIn(const fs::path& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return 0;
  return static_cast<size_t>(std::distance(fs::directory_iterator(folder), {}));
}

TEST(CliTrack, CtrlCKeepsTheFinishedFramesAndResumeGivesTheUninterruptedResult) {
  TVM_REQUIRE_SHARED(prism, "prism");
  test::ScratchDir dir;
  const fs::path input = shortCopy(prism, dir / "input", 12);
  // Every frame runs all its iterations (no convergence stop), so frames take a steady while.
  // clang-format off
  const std::vector<std::string> base = {
      TVM_CLI, "track", input.string(), "--centers", "120", "--grid", "64", "--seed", "5",
      "--lloyd-iterations", "30", "--max-iterations", "80", "--convergence", "0", "--quiet"};
  // clang-format on
  const auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> arguments = base;
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    return arguments;
  };

  const fs::path whole = dir / "whole";
  const auto uninterrupted = runCommand(with({"--out", whole.string()}));
  ASSERT_EQ(uninterrupted.exitCode, 0) << uninterrupted.err;
  EXPECT_TRUE(report(whole)["complete"].get<bool>());
  EXPECT_FALSE(fs::exists(whole / "tracking_state.bin"));

  // Ctrl-C once a few frames are written (two files per frame: centers and transforms).
  const fs::path part = dir / "part";
  test::RunningCommand running(with({"--out", part.string()}));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (filesIn(part / "centers") < 6 && !running.finished() &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  running.signal(SIGINT);
  const auto interrupted = running.wait();
  ASSERT_EQ(interrupted.exitCode, 130) << "the run finished before Ctrl-C: " << interrupted.err;
  EXPECT_THAT(interrupted.err, HasSubstr("--resume " + part.string()));
  const auto partial = report(part);
  EXPECT_FALSE(partial["complete"].get<bool>());
  const size_t done = partial["frames_done"].get<size_t>();
  EXPECT_GE(done, 3u);
  EXPECT_LT(done, 12u);
  EXPECT_EQ(partial["frames"].size(), done);
  EXPECT_TRUE(fs::exists(part / "tracking_state.bin"));
  EXPECT_EQ(filesIn(part / "meshes"), 12u);  // the meshes are all there from the start
  for (size_t f = 0; f < done; ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "mesh_%04zu.bin", f);
    EXPECT_EQ(test::fileBytes(part / "centers" / name), test::fileBytes(whole / "centers" / name))
        << name;
  }

  // A parameter given again must agree with the interrupted run's.
  const auto mismatch =
      runCommand({TVM_CLI, "track", input.string(), "--resume", part.string(), "--centers", "100"});
  EXPECT_EQ(mismatch.exitCode, 1);
  EXPECT_THAT(mismatch.err, HasSubstr("--centers 100 differs from the interrupted run's 120"));
  const auto elsewhere =
      runCommand({TVM_CLI, "track", prism.string(), "--resume", part.string(), "--quiet"});
  EXPECT_EQ(elsewhere.exitCode, 1);
  EXPECT_THAT(elsewhere.err, HasSubstr("another sequence"));

  // Resumed with the run's own parameters (one repeated, agreeing): the same files.
  const auto resumed = runCommand(
      {TVM_CLI, "track", input.string(), "--resume", part.string(), "--seed", "5", "--quiet"});
  ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
  const auto final = report(part);
  EXPECT_TRUE(final["complete"].get<bool>());
  EXPECT_EQ(final["frames"].size(), 12u);
  EXPECT_EQ(final["settings"], report(whole)["settings"]);
  EXPECT_FALSE(fs::exists(part / "tracking_state.bin"));
  ASSERT_EQ(filesIn(part / "centers"), filesIn(whole / "centers"));
  for (const auto& entry : fs::directory_iterator(whole / "centers"))
    EXPECT_EQ(test::fileBytes(part / "centers" / entry.path().filename()),
              test::fileBytes(entry.path()))
        << entry.path().filename();
  const Sequence tracked = loadSequence(part);
  EXPECT_EQ(tracked.frameCount(), 12);
  EXPECT_EQ(tracked.centersPerFrame(), 120);
  const auto again = runCommand({TVM_CLI, "track", input.string(), "--resume", part.string()});
  EXPECT_EQ(again.exitCode, 1);
  EXPECT_THAT(again.err, HasSubstr("complete"));
}

// A run killed after its first frame's report but before that frame's state (the report is
// written first) leaves no tracking_state.bin: --resume starts the run over with its own
// parameters and gives the uninterrupted run's files; the kill's leftover temporaries go.
TEST(CliTrack, AResumeOfARunKilledBeforeItsFirstStateStartsOver) {
  test::ScratchDir dir;
  const fs::path rod = dir / "rod";
  test::writeRodSequence(rod, 4, false);
  const std::vector<std::string> track = {TVM_CLI,    "track",  rod.string(), "--centers",
                                          "3",        "--grid", "48",         "--lloyd-iterations",
                                          "5",        "--seed", "4",          "--quiet",
                                          "--inside", "parity"};
  std::vector<std::string> whole = track, part = track;
  whole.insert(whole.end(), {"--out", (dir / "whole").string()});
  part.insert(part.end(), {"--out", (dir / "part").string()});
  ASSERT_EQ(runCommand(whole).exitCode, 0);
  ASSERT_EQ(runCommand(part).exitCode, 0);

  // What the kill leaves: frame 0's files and a report that counts it, no state, and the
  // temporary of the state's write that was cut short.
  nlohmann::json killed = report(dir / "part");
  killed["complete"] = false;
  killed["frames_done"] = 1;
  killed["frames"] = nlohmann::json::array({killed["frames"][0]});
  killed.erase("metrics");
  std::ofstream(dir / "part" / "tracking.json") << killed.dump(2) << "\n";
  for (int f = 1; f < 4; ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "mesh_%04d.bin", f);
    fs::remove(dir / "part" / "centers" / name);
    std::snprintf(name, sizeof name, "transform_3_%04d.txt", f);
    fs::remove(dir / "part" / "centers" / name);
  }
  ASSERT_FALSE(fs::exists(dir / "part" / "tracking_state.bin"));
  std::ofstream(dir / "part" / ".tracking_state.bin.tmp-999999-0") << "cut short";

  const auto resumed =
      runCommand({TVM_CLI, "track", rod.string(), "--resume", (dir / "part").string(), "--quiet"});
  ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
  EXPECT_FALSE(fs::exists(dir / "part" / ".tracking_state.bin.tmp-999999-0"));
  ASSERT_EQ(filesIn(dir / "part" / "centers"), filesIn(dir / "whole" / "centers"));
  for (const auto& entry : fs::directory_iterator(dir / "whole" / "centers"))
    EXPECT_EQ(test::fileBytes(dir / "part" / "centers" / entry.path().filename()),
              test::fileBytes(entry.path()))
        << entry.path().filename();
  nlohmann::json expected = report(dir / "whole"), found = report(dir / "part");
  expected.erase("seconds");
  found.erase("seconds");
  EXPECT_EQ(found, expected);
}

// Frames that stop at the iteration cap are named after the run (stderr) and by inspect
// (stderr, its JSON and its text report); a run whose frames meet the threshold on their last
// allowed iteration has converged and says nothing.
TEST(CliTrack, FramesStoppedAtTheIterationCapAreNamed) {
  test::ScratchDir dir;
  const fs::path rod = dir / "rod";
  test::writeRodSequence(rod, 4, false);
  const auto track = [&](const std::string& convergence, const fs::path& out) {
    return runCommand({TVM_CLI,      "track",
                       rod.string(), "--centers",
                       "3",          "--grid",
                       "48",         "--lloyd-iterations",
                       "5",          "--inside",
                       "parity",     "--max-iterations",
                       "1",          "--max-iterations-first",
                       "1",          "--convergence",
                       convergence,  "--out",
                       out.string(), "--quiet"});
  };
  const fs::path capped = dir / "capped";
  const auto run = track("0", capped);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_THAT(run.err, HasSubstr("warning: tracking stopped at the iteration cap"));
  EXPECT_THAT(run.err, HasSubstr("3 of 3 tracked frames (1–3)"));
  EXPECT_THAT(run.err, HasSubstr("now 1 per frame, 1 for frame 1"));
  EXPECT_THAT(run.err, HasSubstr("--max-iterations"));
  // The figures it states are tracking.json's: the largest last move in voxels.
  const nlohmann::json json = report(capped);
  double largest = 0;
  for (size_t f = 1; f < json["frames"].size(); ++f)
    largest = std::max(largest, json["frames"][f]["last_move"].get<double>());
  ASSERT_GT(largest, 0.0);
  std::ostringstream voxels;
  voxels.precision(3);
  voxels << largest / json["voxel_size"].get<double>() << " voxel";
  EXPECT_THAT(run.err, HasSubstr(voxels.str()));

  const auto inspect = runCommand({TVM_CLI, "inspect", capped.string(), "--json"});
  ASSERT_EQ(inspect.exitCode, 0) << inspect.err;
  EXPECT_THAT(inspect.err, HasSubstr("3 of 3 tracked frames (1–3)"));
  const auto convergence = nlohmann::json::parse(inspect.out)["convergence"];
  EXPECT_EQ(convergence["converged"], false);
  EXPECT_EQ(convergence["capped_ranges"], nlohmann::json::parse("[[1, 3]]"));
  const auto text = runCommand({TVM_CLI, "inspect", capped.string(), "--quiet"});
  EXPECT_THAT(text.out, ContainsRegex("frames at iteration cap +1–3 \\(3 of 3\\)"));

  // A threshold met at once: still one iteration, but converged.
  const fs::path met = dir / "met";
  const auto quiet = track("1000", met);
  ASSERT_EQ(quiet.exitCode, 0) << quiet.err;
  EXPECT_THAT(quiet.err, Not(HasSubstr("iteration cap")));
  EXPECT_EQ(report(met)["frames"][2]["iterations"], 1);
  const auto metText = runCommand({TVM_CLI, "inspect", met.string(), "--quiet"});
  EXPECT_THAT(metText.out, ContainsRegex("frames at iteration cap +none"));
  EXPECT_THAT(metText.err, Not(HasSubstr("iteration cap")));
}

}  // namespace
}  // namespace tvm
