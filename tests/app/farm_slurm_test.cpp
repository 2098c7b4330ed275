// tvm farm on a real one-node Slurm cluster (slurm_cluster.h): a job array of three generated
// sequences and a broken one, one task stopped by SIGTERM once its first checkpoint exists
// and requeued, the QA tasks after their tracking and the summary after everything. Every
// tracked copy must equal an uninterrupted local run's bit for bit, and the summary must list
// all of them, the broken one as a failure with its reason.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "app/slurm_cluster.h"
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

// Polls until `done` or the guard runs out (a wedged cluster must not hang CI).
template <class Done>
bool waitFor(Done done, double seconds = 300) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

const char* const kTrackOptions =
    "--centers 60 --grid 40 --lloyd-iterations 30 --max-iterations 20";

// Every file a tracking writes besides tracking.json (whose timings differ), byte for byte,
// and tracking.json's per-frame figures.
void expectSameTracking(const fs::path& farmed, const fs::path& local) {
  size_t files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(local)) {
    if (!entry.is_regular_file() || entry.path().filename() == "tracking.json") continue;
    const fs::path other = farmed / fs::relative(entry.path(), local);
    EXPECT_EQ(test::fileBytes(entry.path()), test::fileBytes(other)) << other;
    ++files;
  }
  EXPECT_GT(files, 10u);
  nlohmann::json a = json(farmed / "tracking.json")["frames"],
                 b = json(local / "tracking.json")["frames"];
  EXPECT_EQ(a, b) << farmed;
}

TEST(FarmSlurm, TracksQAsAndSummarizesWithARequeuedTask) {
  const std::string why = test::SlurmCluster::unavailableReason();
  if (!why.empty()) GTEST_SKIP() << why;
  test::ScratchDir dir;
  // The second sequence is the longest, so it is still running when its checkpoint appears.
  const std::vector<std::pair<std::string, std::string>> clips = {
      {"idle", "16"}, {"walk", "120"}, {"squat", "16"}};
  std::vector<fs::path> inputs;
  fs::create_directories(dir / "in");
  for (const auto& [clip, frames] : clips) {
    inputs.push_back(dir / "in" / clip);
    const auto synth = runCommand({TVM_CLI, "synth", inputs.back().string(), "--clip", clip,
                                   "--frames", frames, "--vertices", "1500"});
    ASSERT_EQ(synth.exitCode, 0) << synth.err;
  }
  fs::create_directories(dir / "in" / "broken");  // no meshes: its tracking fails
  inputs.push_back(dir / "in" / "broken");

  test::SlurmCluster cluster;
  const fs::path farm = dir / "farm";
  std::vector<std::string> submit = {
      TVM_CLI, "farm", "submit", "--out", farm.string(), "--track-options", kTrackOptions};
  for (const fs::path& input : inputs)
    submit.push_back(input.string());
  const auto submitted = runCommand(submit);
  ASSERT_EQ(submitted.exitCode, 0) << submitted.err << cluster.logs();
  const nlohmann::json record = json(farm / "farm.json");
  const std::string track = record["jobs"]["track"], summary = record["jobs"]["summary"];
  const std::string task = track + "_1";

  // Stop task 1 once its first checkpoint is written, as a preemption would.
  const fs::path walk = farm / "tracked" / "walk";
  ASSERT_TRUE(waitFor([&] { return fs::exists(walk / "tracking_state.bin"); })) << cluster.logs();
  // By the task's own job id while it runs: a signal to "<array>_<task>" can reach the
  // array's record of its pending tasks, which Slurm refuses ("try again later") and scancel
  // retries until they run, signalling them all.
  std::string jobId;
  ASSERT_TRUE(waitFor([&] {
    const auto q = cluster.run(
        {"/usr/bin/squeue", "--noheader", "--array", "--jobs", track, "--format", "%i %A %T"});
    std::istringstream lines(q.out);
    for (std::string id, job, state; lines >> id >> job >> state;)
      if (id == task && state == "RUNNING") jobId = job;
    return !jobId.empty();
  }));
  // scancel delivers the signal at once but, once the task has requeued itself, goes on
  // retrying ("Job can not be altered now") until it runs again: it is stopped then.
  test::RunningCommand cancel({"/usr/bin/scancel", "--batch", "--signal=TERM", jobId});
  // The job script requeues it; Slurm holds a requeued job for a while (BeginTime), which the
  // test, as an impatient operator, lifts.
  ASSERT_TRUE(waitFor([&] {
    const auto q = cluster.run(
        {"/usr/bin/squeue", "--noheader", "--array", "--jobs", track, "--format", "%i|%T|%r"});
    return q.out.find(task + "|PENDING") != std::string::npos;
  })) << test::fileBytes(farm / "logs/track_1.log");
  cancel.signal(SIGTERM);
  cancel.wait();
  const auto status = runCommand({TVM_CLI, "farm", "status", farm.string()});
  EXPECT_EQ(status.exitCode, 0) << status.err;
  EXPECT_THAT(status.out, HasSubstr("walk: queued"));
  cluster.run({"/usr/bin/scontrol", "update", "JobId=" + task, "StartTime=now"});

  ASSERT_TRUE(waitFor([&] { return fs::exists(farm / "index.json"); }))
      << test::fileBytes(farm / "logs/track_1.log") << cluster.logs();
  const std::string log = test::fileBytes(farm / "logs/track_1.log");
  EXPECT_THAT(log, HasSubstr("signal received"));
  EXPECT_THAT(log, HasSubstr("requeueing"));
  EXPECT_THAT(log, HasSubstr("tvm farm: resuming"));

  const nlohmann::json index = json(farm / "index.json");
  ASSERT_EQ(index["sequences"].size(), 4u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(index["sequences"][i]["state"], "done") << index["sequences"][i];
    EXPECT_GT(index["sequences"][i]["metrics"]["dfu_mean"].get<double>(), 0.0);
    EXPECT_TRUE(fs::exists(index["sequences"][i]["report"].get<std::string>()));
  }
  ASSERT_EQ(index["failures"].size(), 1u);
  EXPECT_EQ(index["failures"][0]["name"], "broken");
  EXPECT_THAT(index["failures"][0]["reason"].get<std::string>(), HasSubstr("tvm:"));

  // Bit for bit what an uninterrupted run on this machine writes.
  for (size_t i = 0; i < 3; ++i) {
    const fs::path local = dir / ("local_" + clips[i].first);
    std::vector<std::string> args = {TVM_CLI, "track",        inputs[i].string(),
                                     "--out", local.string(), "--quiet"};
    std::istringstream options(kTrackOptions);
    for (std::string w; options >> w;)
      args.push_back(w);
    ASSERT_EQ(runCommand(args).exitCode, 0);
    expectSameTracking(farm / "tracked" / clips[i].first, local);
  }
  const auto collected = runCommand({TVM_CLI, "farm", "collect", farm.string()});
  EXPECT_EQ(collected.exitCode, 0) << collected.err;
  EXPECT_THAT(collected.out, HasSubstr("walk\tdone"));
  (void)summary;
}

}  // namespace
}  // namespace tvm
