// tvm farm without a cluster: the folder and job scripts submit writes (--dry-run), the
// templates' placeholders, the parsers of Slurm's output and the status the folders give.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/farm/farm_folder.h"
#include "app/farm/farm_index.h"
#include "app/farm/farm_status.h"
#include "app/farm/job_scripts.h"
#include "app/farm/slurm.h"
#include "pipeline/model/error.h"
#include "support/run_command.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

namespace fs = std::filesystem;
using test::runCommand;
using ::testing::HasSubstr;
using ::testing::Not;

TEST(FarmScripts, TemplatesFillEveryPlaceholderAndQuoteForBash) {
  EXPECT_EQ(farm::fillTemplate("a @X@ b@Y@ --signal=B:TERM@120\n", {{"X", "1"}, {"Y", "2"}}, "t"),
            "a 1 b2 --signal=B:TERM@120\n");
  EXPECT_THROW(farm::fillTemplate("@NOPE@", {}, "t"), Error);
  EXPECT_EQ(farm::shellQuoted("/a/b-c.d"), "/a/b-c.d");
  EXPECT_EQ(farm::shellQuoted("it's here"), "'it'\\''s here'");
  EXPECT_EQ(farm::shellQuoted(""), "''");
  for (const char* name : farm::kTemplateNames)
    EXPECT_FALSE(farm::templateText(name).empty()) << name;
}

TEST(FarmScripts, SubmitDryRunWritesTheFolderAndValidScripts) {
  test::ScratchDir dir;
  for (const char* name : {"a", "b"})
    fs::create_directories(dir / "in" / name);
  std::ofstream(dir / "list.txt") << "# two sequences\nin/a\n\nin/b\n";
  const fs::path farmDir = dir / "farm";
  const auto result =
      runCommand({TVM_CLI, "farm", "submit", "--list", (dir / "list.txt").string(), "--out",
                  farmDir.string(), "--partition", "gpu", "--time", "2:00:00", "--track-options",
                  "--centers 60 --grid 48", "--dry-run"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const farm::Farm f = farm::readFarm(farmDir);
  ASSERT_EQ(f.sequences.size(), 2u);
  EXPECT_EQ(f.sequences[1].name, "b");
  EXPECT_EQ(f.sequences[1].output, farmDir / "tracked" / "b");
  EXPECT_EQ(f.trackOptions, (std::vector<std::string>{"--centers", "60", "--grid", "48"}));
  EXPECT_EQ(test::fileBytes(farmDir / "tasks.txt"),
            (dir / "in/a").string() + "\t" + (farmDir / "tracked/a").string() + "\ta\n" +
                (dir / "in/b").string() + "\t" + (farmDir / "tracked/b").string() + "\tb\n");
  const std::string track = test::fileBytes(farmDir / "jobs/track.sbatch");
  EXPECT_THAT(track, HasSubstr("#SBATCH --array=0-1\n"));
  EXPECT_THAT(track, HasSubstr("#SBATCH --partition=gpu\n#SBATCH --time=2:00:00\n"));
  EXPECT_THAT(track, HasSubstr("#SBATCH --requeue"));
  EXPECT_THAT(track, HasSubstr("--quiet --centers 60 --grid 48"));
  EXPECT_THAT(track, Not(HasSubstr("@FARM")));
  for (const char* script : {"common.sh", "track.sbatch", "qa.sbatch", "summary.sbatch"}) {
    ASSERT_TRUE(fs::exists(farmDir / "jobs" / script)) << script;
    const auto syntax = runCommand({"/bin/bash", "-n", (farmDir / "jobs" / script).string()});
    EXPECT_EQ(syntax.exitCode, 0) << script << ": " << syntax.err;
  }
  EXPECT_FALSE(fs::exists(farmDir / "jobs/segment.sbatch"));
  const auto status = runCommand({TVM_CLI, "farm", "status", farmDir.string()});
  EXPECT_EQ(status.exitCode, 0) << status.err;
  EXPECT_THAT(status.out, HasSubstr("a: queued — not submitted"));
}

TEST(FarmScripts, SubmitRefusesBadListsAndFolders) {
  test::ScratchDir dir;
  std::ofstream(dir / "list.txt") << "missing\n";
  const auto list = runCommand({TVM_CLI, "farm", "submit", "--list", (dir / "list.txt").string(),
                                "--out", (dir / "f").string(), "--dry-run"});
  EXPECT_EQ(list.exitCode, 1);
  EXPECT_THAT(list.err, HasSubstr("list.txt:1: 'missing' is not a folder"));
  const auto engine = runCommand({TVM_CLI, "farm", "submit", dir.path().string(), "--engine", "pbs",
                                  "--out", (dir / "f").string()});
  EXPECT_EQ(engine.exitCode, 1);
  EXPECT_THAT(engine.err, HasSubstr("--engine pbs is not supported"));
  const auto blank = runCommand({TVM_CLI, "farm", "submit", dir.path().string(), "--out",
                                 (dir / "a b").string(), "--dry-run"});
  EXPECT_EQ(blank.exitCode, 1);
  EXPECT_THAT(blank.err, HasSubstr("may not hold blanks"));
}

TEST(FarmScripts, ParsesSqueueAndJobCompletionLines) {
  const auto queue =
      farm::parseQueue("7_0|RUNNING|None\n7_2|PENDING|BeginTime\n9|PENDING|Dependency\n");
  ASSERT_EQ(queue.size(), 3u);
  EXPECT_EQ(queue.at("7_2").reason, "BeginTime");
  EXPECT_EQ(queue.at("9").state, "PENDING");
  const auto done = farm::parseJobCompletions(
      "JobId=8 UserId=root(0) JobState=COMPLETED ArrayJobId=7 ArrayTaskId=1 ExitCode=0:0\n"
      "JobId=12 JobState=TIMEOUT ArrayJobId=11 ArrayTaskId=0 ExitCode=0:15\n"
      "JobId=9 JobState=FAILED ArrayJobId=0 ArrayTaskId=4294967294 ExitCode=1:0\n",
      {"7", "9"});
  ASSERT_EQ(done.size(), 2u);  // job 11 is not this farm's
  EXPECT_EQ(done.at("7_1").state, "COMPLETED");
  EXPECT_EQ(done.at("9").exitCode, "1:0");
}

// Status from a scheduler view and the folders: running with frames, queued with the reason,
// a failure with the log's error line and the scheduler's record, done once QA wrote.
TEST(FarmScripts, StatusCombinesTheQueueWithTheFolders) {
  test::ScratchDir dir;
  farm::Farm f;
  f.folder = dir.path();
  f.jobs.track = "7";
  f.jobs.qa = "8";
  f.sequences = farm::farmSequences({dir / "w", dir / "x", dir / "y", dir / "z"}, dir.path());
  for (const char* sub : {"logs", "qa", "state"})
    fs::create_directories(dir / sub);
  fs::create_directories(f.sequences[0].output);
  std::ofstream(f.sequences[0].output / "tracking.json")
      << R"({"complete": false, "frames_done": 12, "frame_count": 600})";
  std::ofstream(dir / "logs/track_2.log") << "tvm farm: task 2\ntvm: /in/y: no mesh files\n";
  std::ofstream(dir / "state/track_2.exit") << "1\n";
  fs::create_directories(f.sequences[3].output);
  std::ofstream(f.sequences[3].output / "tracking.json") << R"({"complete": true})";
  std::ofstream(dir / "qa/z.json") << R"({"frames": 3, "centers_per_frame": 5,
      "dfu": {"mean": 0.1, "max": 0.2}, "centers_outside": {"total": 0},
      "kabsch_rmsd": {"rms": 0.01}, "pca_compactness": {"percent": 2.0}, "irregularity": 0.3,
      "cell_volume_drift": {"rms": 0.05}})";
  farm::SchedulerView view;
  view.queued["7_0"] = {"RUNNING", "None", ""};
  view.queued["7_1"] = {"PENDING", "Resources", ""};
  view.finished["7_2"] = {"FAILED", "", "1:0"};
  const auto status = farm::farmStatus(f, view);
  ASSERT_EQ(status.size(), 4u);
  EXPECT_EQ(status[0].detail, "running 12 of 600 frames");
  EXPECT_EQ(status[1].detail, "queued (Resources)");
  EXPECT_EQ(status[2].state, farm::SequenceState::Failed);
  EXPECT_EQ(status[2].detail, "track task 7_2 FAILED (exit 1:0): tvm: /in/y: no mesh files");
  EXPECT_EQ(status[3].state, farm::SequenceState::Done);
  const nlohmann::json index = farm::farmIndex(f, status);
  EXPECT_EQ(index["failures"].size(), 1u);
  EXPECT_EQ(index["failures"][0]["name"], "y");
  EXPECT_EQ(index["sequences"][3]["metrics"]["dfu_mean"], 0.1);
  EXPECT_THAT(farm::indexTable(index), HasSubstr("z\tdone\t0.1000\t0\t0.01\tdone"));
}

}  // namespace
}  // namespace tvm
