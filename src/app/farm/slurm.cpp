#include "app/farm/slurm.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "app/farm/child_process.h"
#include "pipeline/model/error.h"

namespace tvm::farm {
namespace {

std::string trimmed(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ' || text.back() == '\r'))
    text.pop_back();
  return text;
}

std::string joined(const std::vector<std::string>& jobs) {
  std::string list;
  for (const std::string& job : jobs)
    if (!job.empty()) list += (list.empty() ? "" : ",") + job;
  return list;
}

// "Key=value" fields of a line of scontrol's or jobcomp's output.
std::map<std::string, std::string> fieldsOf(const std::string& line) {
  std::map<std::string, std::string> fields;
  std::istringstream in(line);
  std::string word;
  while (in >> word) {
    const size_t eq = word.find('=');
    if (eq != std::string::npos) fields[word.substr(0, eq)] = word.substr(eq + 1);
  }
  return fields;
}

}  // namespace

std::string submitJob(const std::filesystem::path& script, const std::string& dependency) {
  std::vector<std::string> args = {"sbatch", "--parsable"};
  if (!dependency.empty()) args.push_back("--dependency=" + dependency);
  args.push_back(script.string());
  const ProcessOutput result = runProcess(args);
  if (result.exitCode != 0)
    throw Error("farm: sbatch " + script.string() + " failed: " + trimmed(result.err));
  // --parsable: "<id>" or "<id>;<cluster>".
  const std::string out = trimmed(result.out);
  return out.substr(0, out.find(';'));
}

std::map<std::string, TaskState> parseQueue(const std::string& text) {
  std::map<std::string, TaskState> tasks;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const size_t a = line.find('|'), b = line.find('|', a + 1);
    if (a == std::string::npos || b == std::string::npos) continue;
    tasks[line.substr(0, a)] = {line.substr(a + 1, b - a - 1), trimmed(line.substr(b + 1)), ""};
  }
  return tasks;
}

std::map<std::string, TaskState> queuedTasks(const std::vector<std::string>& jobs) {
  const std::string list = joined(jobs);
  if (list.empty()) return {};
  const ProcessOutput result =
      runProcess({"squeue", "--noheader", "--array", "--jobs", list, "--format", "%i|%T|%r"});
  // squeue refuses ids it has forgotten ("Invalid job id"): then nothing of them is queued.
  if (result.exitCode != 0 && result.err.find("Invalid job id") == std::string::npos)
    throw Error("farm: squeue failed: " + trimmed(result.err));
  return parseQueue(result.out);
}

std::map<std::string, TaskState> parseJobCompletions(const std::string& text,
                                                     const std::vector<std::string>& jobs) {
  std::map<std::string, TaskState> tasks;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const auto f = fieldsOf(line);
    const auto array = f.find("ArrayJobId"), task = f.find("ArrayTaskId"), id = f.find("JobId");
    std::string key, job;
    if (array != f.end() && task != f.end() && array->second != "0" &&
        array->second != "4294967294") {
      job = array->second;
      key = job + "_" + task->second;
    } else if (id != f.end()) {
      job = key = id->second;
    }
    if (key.empty() || std::find(jobs.begin(), jobs.end(), job) == jobs.end()) continue;
    const auto state = f.find("JobState"), code = f.find("ExitCode");
    tasks[key] = {state == f.end() ? "" : state->second, "", code == f.end() ? "" : code->second};
  }
  return tasks;
}

std::map<std::string, TaskState> finishedTasks(const std::vector<std::string>& jobs) {
  std::map<std::string, TaskState> tasks;
  if (joined(jobs).empty()) return tasks;
  const ProcessOutput config = runProcess({"scontrol", "show", "config"});
  std::istringstream lines(config.out);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("JobCompLoc", 0) != 0) continue;
    const std::string path = trimmed(line.substr(line.find('=') + 1));
    const std::string file =
        path.empty() || path.front() == '(' ? "" : path.substr(path.find_first_not_of(' '));
    std::ifstream in(file);
    std::ostringstream text;
    text << in.rdbuf();
    tasks = parseJobCompletions(text.str(), jobs);
  }
  // sacct where accounting runs (without slurmdbd it says so and lists nothing).
  const ProcessOutput sacct = runProcess({"sacct", "--noheader", "--parsable2", "--jobs",
                                          joined(jobs), "--format", "JobID,State,ExitCode"});
  if (sacct.exitCode == 0) {
    std::istringstream in(sacct.out);
    for (std::string line; std::getline(in, line);) {
      std::istringstream fields(line);
      std::string id, state, code;
      if (!std::getline(fields, id, '|') || !std::getline(fields, state, '|')) continue;
      std::getline(fields, code, '|');
      if (id.find('.') != std::string::npos) continue;  // a step (batch, extern)
      if (state == "PENDING" || state == "RUNNING" || state == "REQUEUED") continue;
      tasks[id] = {state.substr(0, state.find(' ')), "", code};
    }
  }
  return tasks;
}

}  // namespace tvm::farm
