#pragma once
// The kill harness: runs a `tvm` command, kills it with SIGKILL at a random moment, and
// checks what a user then finds: the input untouched, nothing half-written under a final
// name (the output folder is absent, or holds only whole files of the uninterrupted run's),
// and a recovery — `tvm track --resume`, or the same command again — that gives the
// uninterrupted run's files bit for bit, with no hidden partial folder or temporary left.
// kill_harness_test.cpp runs a few trials per scenario; TVM_KILL_TRIALS=N (bench/
// kill_harness.sh) runs the long mode.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace tvm::test {

// Every regular file under a folder, hidden ones included: relative path → bytes.
using FileTree = std::map<std::string, std::string>;
FileTree readTree(const std::filesystem::path& folder);
// tracking.json less its timings (the one thing a resumed run may write differently).
FileTree comparable(FileTree files);
// The first difference between two trees, for a failure message ("" when equal).
std::string firstDifference(const FileTree& found, const FileTree& expected);
// A path with a hidden (dot) part: a writer's temporary.
bool isHiddenPath(const std::string& relative);
std::string slurp(const std::filesystem::path& path);
double since(std::chrono::steady_clock::time_point start);
void sleepSeconds(double seconds);

enum class KillScenario {
  Save,      // `tvm edit --translate … --out DIR`, killed while it saves (after its partial
             // folder appears); recovery: the same command again
  Edit,      // `tvm edit --log edits.json --out DIR` (three strokes), killed anywhere in the
             // run; recovery: the same command again
  Track,     // `tvm track … --out DIR` (frame by frame, with checkpoints), killed anywhere; then
             // --resume, itself killed in half the trials, until it completes
  Autosave,  // the workstation's autosave after every committed stroke of the edit log
             // (tests/tools/autosave_writer.cpp), killed anywhere; recovery: the autosave
             // replayed with `tvm edit --log`, as Recover replays it
};
const char* nameOf(KillScenario scenario);

// What the trials of one scenario found.
struct KillTrials {
  int trials = 0;
  int finishedBeforeKill = 0;   // the kill came after the run had ended
  int killedWithoutOutput = 0;  // killed while the output folder did not exist yet
  int killedWithOutput = 0;     // killed with the output folder there (a tracking run's)
  int partialFoldersLeft = 0;   // kills that left a hidden .DIR.partial-XXXXXX beside it
  int temporariesLeft = 0;      // kills that left a hidden temporary file in the output
  int resumesKilled = 0;        // tracking: resumes that were killed as well
  int recoveries = 0;           // recovery runs (resume or again), all to completion
  double seconds = 0;
  std::vector<std::string> failures;  // each names the trial, the file and what was expected
  std::string summary() const;
};

class KillHarness {
 public:
  // `tvm`: the command-line tool; `autosaveWriter`: tests/tools/autosave_writer; `work`: an
  // empty scratch folder the harness fills.
  KillHarness(std::filesystem::path tvm, std::filesystem::path autosaveWriter,
              std::filesystem::path work, std::uint64_t seed);
  // Makes the input (`tvm synth`: 12 frames, ~1500 vertices, 80 centers), the edit log, and
  // each scenario's uninterrupted reference. Throws std::runtime_error when one fails.
  void prepare();
  KillTrials run(KillScenario scenario, int trials);

 private:
  struct Reference {
    FileTree files;          // tracking.json without its timings
    double seconds = 0;      // the uninterrupted run's wall time
    double saveSeconds = 0;  // from its partial folder's appearance to the end
  };
  std::vector<std::string> command(KillScenario scenario, const std::filesystem::path& out) const;
  Reference reference(KillScenario scenario);
  void trial(KillScenario scenario, int index, KillTrials& found);
  // The autosave scenario (kill_harness_autosave.cpp): its references are the edit runs of
  // each prefix of the log, since a kill may come after any stroke's autosave.
  void prepareAutosave();
  void autosaveTrial(int index, KillTrials& found);

  std::filesystem::path tvm_, autosaveWriter_, work_, input_, log_;
  std::vector<FileTree> prefixRuns_;  // [k]: `tvm edit --log` of the log's first k strokes
  double autosaveSeconds_ = 0;        // the uninterrupted writer's wall time
  std::mt19937_64 random_;
  FileTree inputFiles_;
  std::map<KillScenario, Reference> references_;
};

}  // namespace tvm::test
