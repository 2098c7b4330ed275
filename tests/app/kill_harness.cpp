#include "app/kill_harness.h"

#include <signal.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "pipeline/formats/hidden_temporaries.h"
#include "support/run_command.h"

namespace tvm::test {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

// tracking.json less its timings (the one thing a resumed run may write differently).
std::string withoutTimings(const std::string& report) {
  nlohmann::json json = nlohmann::json::parse(report, nullptr, false);
  if (json.is_discarded()) return report;  // compared as it is: a torn file shows as such
  json.erase("seconds");
  return json.dump(2);
}

}  // namespace

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

double since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

bool isHiddenPath(const std::string& relative) {
  for (const fs::path& part : fs::path(relative))
    if (part.string().size() > 1 && part.string()[0] == '.') return true;
  return false;
}

FileTree comparable(FileTree files) {
  const auto report = files.find("tracking.json");
  if (report != files.end()) report->second = withoutTimings(report->second);
  return files;
}

// The first difference between two trees, for a failure message ("" when equal).
std::string firstDifference(const FileTree& found, const FileTree& expected) {
  for (const auto& [path, bytes] : expected) {
    const auto f = found.find(path);
    if (f == found.end()) return path + " is missing";
    if (f->second == bytes) continue;
    const nlohmann::json a = nlohmann::json::parse(f->second, nullptr, false),
                         b = nlohmann::json::parse(bytes, nullptr, false);
    if (!a.is_discarded() && !b.is_discarded()) {
      // JSON: name the first value that differs.
      const nlohmann::json patch = nlohmann::json::diff(b, a);
      if (!patch.empty()) {
        const std::string at = patch[0].value("path", std::string());
        const nlohmann::json::json_pointer pointer(at);
        return path + " differs at " + at + ": " +
               (a.contains(pointer) ? a.at(pointer).dump() : "(none)") + ", expected " +
               (b.contains(pointer) ? b.at(pointer).dump() : "(none)");
      }
    }
    return path + " differs (" + std::to_string(f->second.size()) + " bytes, expected " +
           std::to_string(bytes.size()) + ")";
  }
  for (const auto& [path, bytes] : found)
    if (!expected.count(path)) return path + " is there and should not be";
  return "";
}

void sleepSeconds(double seconds) {
  std::this_thread::sleep_for(std::chrono::duration<double>(std::max(0.0, seconds)));
}

namespace {

std::vector<fs::path> partialFoldersIn(const fs::path& folder) {
  std::vector<fs::path> found;
  std::error_code ec;
  for (fs::directory_iterator i(folder, ec), end; !ec && i != end; i.increment(ec))
    if (isPartialFolderName(i->path().filename().string())) found.push_back(i->path());
  return found;
}

bool completeRun(const fs::path& out) {
  const nlohmann::json report = nlohmann::json::parse(slurp(out / "tracking.json"), nullptr, false);
  return !report.is_discarded() && report.value("complete", false);
}

}  // namespace

FileTree readTree(const fs::path& folder) {
  FileTree files;
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    if (entry.is_regular_file())
      files[fs::relative(entry.path(), folder).string()] = slurp(entry.path());
  return files;
}

const char* nameOf(KillScenario scenario) {
  switch (scenario) {
    case KillScenario::Save:
      return "save";
    case KillScenario::Edit:
      return "edit";
    case KillScenario::Track:
      return "track";
    case KillScenario::Autosave:
      return "autosave";
  }
  return "?";
}

std::string KillTrials::summary() const {
  std::ostringstream s;
  s << trials << " trials in " << static_cast<int>(seconds + 0.5) << " s: " << finishedBeforeKill
    << " finished before the kill, " << killedWithoutOutput
    << " killed before the folder appeared, " << killedWithOutput << " killed with it there; "
    << partialFoldersLeft << " left a partial folder, " << temporariesLeft << " a temporary file";
  if (resumesKilled > 0) s << ", " << resumesKilled << " resumes killed too";
  s << "; " << recoveries << " recoveries; " << failures.size() << " failures";
  return s.str();
}

KillHarness::KillHarness(fs::path tvm, fs::path autosaveWriter, fs::path work, std::uint64_t seed)
    : tvm_(std::move(tvm)),
      autosaveWriter_(std::move(autosaveWriter)),
      work_(std::move(work)),
      random_(seed) {}

std::vector<std::string> KillHarness::command(KillScenario scenario, const fs::path& out) const {
  switch (scenario) {
    case KillScenario::Save:
      return {tvm_.string(), "edit", input_.string(), "--translate", "3",      "0", "0.02",
              "0",           "0",    "--out",         out.string(),  "--quiet"};
    case KillScenario::Edit:
      return {tvm_.string(), "edit",  input_.string(), "--log",
              log_.string(), "--out", out.string(),    "--quiet"};
    case KillScenario::Autosave:
      return {autosaveWriter_.string(), input_.string(), log_.string(), out.string()};
    case KillScenario::Track:
      // Every frame runs all its iterations, so the run's time spreads over its frames.
      return {tvm_.string(),
              "track",
              input_.string(),
              "--centers",
              "60",
              "--grid",
              "40",
              "--seed",
              "3",
              "--lloyd-iterations",
              "30",
              "--max-iterations",
              "12",
              "--max-iterations-first",
              "12",
              "--convergence",
              "0",
              "--out",
              out.string(),
              "--quiet"};
  }
  return {};
}

void KillHarness::prepare() {
  fs::create_directories(work_);
  input_ = work_ / "input";
  const auto must = [](const std::vector<std::string>& arguments, const std::string& what) {
    const CommandResult r = runCommand(arguments);
    if (r.exitCode != 0)
      throw std::runtime_error("kill harness: " + what + " failed (exit " +
                               std::to_string(r.exitCode) + "): " + r.err);
  };
  must({tvm_.string(), "synth", input_.string(), "--clip", "walk", "--frames", "12", "--vertices",
        "1500", "--centers", "80", "--seed", "2"},
       "tvm synth of the input");
  // The edit log: three strokes of different kinds, on different frames.
  const fs::path logRun = work_ / "log-source";
  must({tvm_.string(),
        "edit",
        input_.string(),
        "--translate",
        "3",
        "0",
        "0.02",
        "0",
        "0",
        "--rotate",
        "20",
        "5",
        "0",
        "1",
        "0",
        "15",
        "--scale",
        "40",
        "8",
        "1.1",
        "--out",
        logRun.string(),
        "--quiet"},
       "tvm edit making the edit log");
  log_ = logRun / "edits.json";
  inputFiles_ = readTree(input_);
  for (KillScenario s : {KillScenario::Save, KillScenario::Edit, KillScenario::Track})
    references_[s] = reference(s);
  prepareAutosave();
}

KillHarness::Reference KillHarness::reference(KillScenario scenario) {
  const fs::path parent = work_ / (std::string("reference-") + nameOf(scenario));
  fs::create_directories(parent);
  const fs::path out = parent / "out";
  Reference r;
  const auto start = Clock::now();
  RunningCommand run(command(scenario, out));
  double partialAt = -1;
  while (!run.finished()) {
    if (partialAt < 0 && !partialFoldersIn(parent).empty()) partialAt = since(start);
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  r.seconds = since(start);
  const CommandResult result = run.wait();
  if (result.exitCode != 0)
    throw std::runtime_error(std::string("kill harness: the uninterrupted ") + nameOf(scenario) +
                             " run failed (exit " + std::to_string(result.exitCode) +
                             "): " + result.err);
  r.saveSeconds = partialAt < 0 ? r.seconds : std::max(1e-3, r.seconds - partialAt);
  r.files = comparable(readTree(out));
  return r;
}

KillTrials KillHarness::run(KillScenario scenario, int trials) {
  KillTrials found;
  const auto start = Clock::now();
  for (int i = 0; i < trials; ++i) {
    if (scenario == KillScenario::Autosave)
      autosaveTrial(i, found);
    else
      trial(scenario, i, found);
  }
  found.trials = trials;
  found.seconds = since(start);
  return found;
}

void KillHarness::trial(KillScenario scenario, int index, KillTrials& found) {
  const Reference& reference = references_.at(scenario);
  const fs::path parent = work_ / (std::string("trials-") + nameOf(scenario));
  const fs::path out = parent / "out";
  fs::remove_all(parent);
  fs::create_directories(parent);
  const std::string name = std::string(nameOf(scenario)) + " trial " + std::to_string(index);
  const auto fail = [&](const std::string& what) { found.failures.push_back(name + ": " + what); };
  std::uniform_real_distribution<double> unit(0.0, 1.0);

  // What must hold after any kill: the input as it was; beside the output nothing but the
  // output and hidden partial folders; the output, when there, only whole files of the
  // uninterrupted run (tracking.json and the resume state aside, which a run rewrites).
  const auto checkAfterKill = [&](const std::string& when) {
    const std::string input = firstDifference(readTree(input_), inputFiles_);
    if (!input.empty()) fail(when + ": the input changed: " + input_.string() + "/" + input);
    for (const auto& entry : fs::directory_iterator(parent)) {
      const std::string entryName = entry.path().filename().string();
      if (entry.path() != out && !isPartialFolderName(entryName))
        fail(when + ": " + entry.path().string() + " appeared beside the output");
    }
    if (!fs::exists(out)) return;
    const FileTree files = readTree(out);
    bool temporaries = false;
    for (const auto& [path, bytes] : files) {
      if (isHiddenPath(path)) {
        temporaries = true;
        continue;
      }
      if (scenario == KillScenario::Track &&
          (path == "tracking.json" || path == "tracking_state.bin"))
        continue;
      const auto expected = reference.files.find(path);
      if (expected == reference.files.end())
        fail(when + ": " + (out / path).string() + " is not a file of the uninterrupted run");
      else if (expected->second != bytes)
        fail(when + ": " + (out / path).string() + " is half-written or wrong (" +
             std::to_string(bytes.size()) + " bytes, expected " +
             std::to_string(expected->second.size()) + ")");
    }
    if (temporaries) ++found.temporariesLeft;
    if (scenario == KillScenario::Track) {
      if (!files.count("tracking.json"))
        fail(when + ": " + out.string() + " has no tracking.json (expected one from the start)");
    } else {
      const std::string difference = firstDifference(files, reference.files);
      if (!difference.empty())
        fail(when + ": " + out.string() + " is there but incomplete: " + difference);
    }
  };

  // Runs `arguments`, kills it `delay` seconds in (counted from its partial folder's
  // appearance when `fromPartial`); returns whether the kill came before it ended.
  const auto runAndKill = [&](const std::vector<std::string>& arguments, double delay,
                              bool fromPartial, bool fromFirstFrame) {
    RunningCommand running(arguments);
    if (fromPartial)
      while (!running.finished() && partialFoldersIn(parent).empty())
        std::this_thread::sleep_for(std::chrono::microseconds(100));
    if (fromFirstFrame)
      while (!running.finished() && !fs::exists(out / "centers" / "mesh_0000.bin"))
        std::this_thread::sleep_for(std::chrono::microseconds(100));
    sleepSeconds(delay);
    running.signal(SIGKILL);
    const CommandResult result = running.wait();
    if (result.exitCode == 128 + SIGKILL) return true;
    if (result.exitCode != 0)
      fail("exit " + std::to_string(result.exitCode) + " before the kill: " + result.err);
    return false;
  };

  // The kill. Trial 0 of a save is killed the moment its partial folder appears and trial 0
  // of a tracking run right after its first frame, so a few trials always cover those.
  bool killed = false;
  if (scenario == KillScenario::Save) {
    const double delay = index == 0 ? 0.0 : unit(random_) * 1.3 * reference.saveSeconds;
    killed = runAndKill(command(scenario, out), delay, true, false);
  } else if (scenario == KillScenario::Track && index == 0) {
    killed = runAndKill(command(scenario, out), 0.0, false, true);
  } else {
    killed =
        runAndKill(command(scenario, out), unit(random_) * 1.1 * reference.seconds, false, false);
  }
  if (!killed) ++found.finishedBeforeKill;
  if (killed && fs::exists(out)) ++found.killedWithOutput;
  if (killed && !fs::exists(out)) ++found.killedWithoutOutput;
  const size_t partials = partialFoldersIn(parent).size();
  if (partials > 0) ++found.partialFoldersLeft;
  checkAfterKill("after the kill");

  // The recovery a user would make.
  std::vector<std::string> again = command(scenario, out);
  if (scenario == KillScenario::Track && fs::exists(out) && !completeRun(out)) {
    const std::vector<std::string> resume = {tvm_.string(), "track",      input_.string(),
                                             "--resume",    out.string(), "--quiet"};
    if (unit(random_) < 0.5 &&
        runAndKill(resume, unit(random_) * reference.seconds, false, false)) {
      ++found.resumesKilled;
      checkAfterKill("after the resume was killed");
    }
    again = completeRun(out) ? std::vector<std::string>{} : resume;
  } else if (fs::exists(out)) {
    again.clear();  // it had finished: nothing to recover
  }
  if (!again.empty()) {
    const bool fresh = again == command(scenario, out);
    const CommandResult result = runCommand(again);
    ++found.recoveries;
    if (result.exitCode != 0)
      fail("the recovery (" + again[1] + ") failed with exit " + std::to_string(result.exitCode) +
           ": " + result.err);
    if (partials > 0 && fresh && result.err.find("removed") == std::string::npos)
      fail("the recovery did not say it removed the partial folder beside it (stderr: " +
           result.err + ")");
  }

  // Then: the uninterrupted run's files bit for bit (tracking.json less its timings), no
  // hidden temporary in the output, no partial folder beside it, the input as it was.
  if (!fs::exists(out)) {
    fail(out.string() + ": missing after the recovery");
    return;
  }
  const FileTree files = readTree(out);
  for (const auto& [path, bytes] : files)
    if (isHiddenPath(path)) fail((out / path).string() + ": a temporary left after the recovery");
  FileTree visible;
  for (const auto& [path, bytes] : files)
    if (!isHiddenPath(path)) visible[path] = bytes;
  const std::string difference = firstDifference(comparable(visible), reference.files);
  if (!difference.empty())
    fail("after the recovery, " + out.string() +
         " differs from the uninterrupted run: " + difference);
  for (const fs::path& partial : partialFoldersIn(parent))
    fail(partial.string() + ": a partial folder left after the recovery");
  const std::string input = firstDifference(readTree(input_), inputFiles_);
  if (!input.empty()) fail("after the recovery, the input changed: " + input);
}

}  // namespace tvm::test
