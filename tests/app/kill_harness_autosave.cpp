// The kill harness's autosave scenario: the workstation writes the whole edit log to its
// autosave file after every committed stroke; a kill at any moment must leave either no
// autosave or one that reads whole, holding the first k strokes of what was done, and the
// recovery (that log replayed, as Recover does) must give the uninterrupted edit run of
// those k strokes bit for bit. The next autosave removes a killed write's temporary.
#include <signal.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>

#include "app/kill_harness.h"
#include "pipeline/edit/document_files.h"
#include "support/run_command.h"

namespace tvm::test {

namespace fs = std::filesystem;

void KillHarness::prepareAutosave() {
  const nlohmann::json log = nlohmann::json::parse(slurp(log_));
  const size_t strokes = log.at("strokes").size();
  const fs::path parent = work_ / "reference-autosave";
  fs::create_directories(parent);
  prefixRuns_.assign(strokes + 1, FileTree{});
  for (size_t k = 1; k <= strokes; ++k) {
    nlohmann::json prefix = log;
    prefix["strokes"].erase(prefix["strokes"].begin() + static_cast<std::ptrdiff_t>(k),
                            prefix["strokes"].end());
    const fs::path prefixLog = parent / ("first-" + std::to_string(k) + ".json");
    std::ofstream(prefixLog) << prefix.dump(2) << "\n";
    const fs::path out = parent / ("edited-" + std::to_string(k));
    const CommandResult r = runCommand({tvm_.string(), "edit", input_.string(), "--log",
                                        prefixLog.string(), "--out", out.string(), "--quiet"});
    if (r.exitCode != 0)
      throw std::runtime_error("kill harness: tvm edit of the first " + std::to_string(k) +
                               " strokes failed: " + r.err);
    prefixRuns_[k] = comparable(readTree(out));
  }
  const auto start = std::chrono::steady_clock::now();
  const CommandResult r = runCommand(command(KillScenario::Autosave, parent / "autosave.json"));
  autosaveSeconds_ = since(start);
  if (r.exitCode != 0)
    throw std::runtime_error("kill harness: the uninterrupted autosave writer failed: " + r.err);
}

void KillHarness::autosaveTrial(int index, KillTrials& found) {
  const fs::path parent = work_ / "trials-autosave";
  const fs::path folder = parent / "autosave";  // the workstation's <app data>/autosave
  const fs::path file = folder / "input.json";
  fs::remove_all(parent);
  fs::create_directories(folder);
  const std::string name = "autosave trial " + std::to_string(index);
  const auto fail = [&](const std::string& what) { found.failures.push_back(name + ": " + what); };
  const auto temporariesIn = [&] {
    int count = 0;
    for (const auto& entry : fs::directory_iterator(folder))
      if (entry.path() != file) {
        if (!isHiddenPath(entry.path().filename().string()))
          fail(entry.path().string() + " appeared beside the autosave");
        ++count;
      }
    return count;
  };

  std::uniform_real_distribution<double> unit(0.0, 1.0);
  RunningCommand running(command(KillScenario::Autosave, file));
  sleepSeconds(unit(random_) * 1.1 * autosaveSeconds_);
  running.signal(SIGKILL);
  const CommandResult result = running.wait();
  const bool killed = result.exitCode == 128 + SIGKILL;
  if (!killed) {
    ++found.finishedBeforeKill;
    if (result.exitCode != 0) fail("the writer failed before the kill: " + result.err);
  }
  if (temporariesIn() > 0) ++found.temporariesLeft;
  const std::string input = firstDifference(readTree(input_), inputFiles_);
  if (!input.empty()) fail("the input changed: " + input);

  if (!fs::exists(file)) {
    if (killed) ++found.killedWithoutOutput;  // before the first stroke's autosave
  } else {
    if (killed) ++found.killedWithOutput;
    // Whole, this folder's, and the first k strokes of the log: what Recover offers.
    const std::optional<EditLog> saved = readAutosave(file, input_);
    const nlohmann::json written = nlohmann::json::parse(slurp(file), nullptr, false);
    const nlohmann::json all = nlohmann::json::parse(slurp(log_)).at("strokes");
    const size_t k = saved ? saved->strokes.size() : 0;
    if (!saved || written.is_discarded()) {
      fail(file.string() + ": torn or unreadable after the kill");
    } else if (k == 0 || k >= prefixRuns_.size() ||
               written.at("strokes") !=
                   nlohmann::json(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(k))) {
      fail(file.string() + ": holds " + std::to_string(k) +
           " strokes that are not the first ones done");
    } else {
      const fs::path recovered = parent / "recovered.json";
      writeEditLog(recovered, *saved);
      const fs::path out = parent / "recovered";
      const CommandResult replay =
          runCommand({tvm_.string(), "edit", input_.string(), "--log", recovered.string(), "--out",
                      out.string(), "--quiet"});
      ++found.recoveries;
      if (replay.exitCode != 0) {
        fail("replaying the autosave failed: " + replay.err);
      } else {
        const std::string difference = firstDifference(comparable(readTree(out)), prefixRuns_[k]);
        if (!difference.empty())
          fail("the recovery differs from the uninterrupted edit of " + std::to_string(k) +
               " strokes: " + difference);
      }
    }
  }

  // The next session autosaves again: whole, and no temporary of the killed write is left.
  const CommandResult next = runCommand(command(KillScenario::Autosave, file));
  if (next.exitCode != 0) fail("the next autosave failed: " + next.err);
  if (temporariesIn() > 0)
    fail("a temporary is left in " + folder.string() + " after the next autosave");
  const std::optional<EditLog> last = readAutosave(file, input_);
  if (!last || last->strokes.size() + 1 != prefixRuns_.size())
    fail(file.string() + ": the next autosave does not hold the whole log");
}

}  // namespace tvm::test
