#pragma once
// The Slurm commands a farm uses, run as processes (child_process.h): sbatch to submit,
// squeue and scontrol for what is queued or running, and — since a cluster without slurmdbd
// has no accounting — the job-completion file (JobCompLoc, jobcomp/filetxt) and sacct where
// accounting runs, for what ended and how.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace tvm::farm {

// Submits a script; `dependency` as sbatch's --dependency (empty: none). Returns the job id.
// Throws Error with sbatch's message when it refuses.
std::string submitJob(const std::filesystem::path& script, const std::string& dependency = {});

// A job or array task as the scheduler reports it. Keys of the maps below are "<job>_<task>"
// for array tasks, "<job>" otherwise.
struct TaskState {
  std::string state;     // PENDING, RUNNING, COMPLETED, FAILED, CANCELLED, TIMEOUT, …
  std::string reason;    // squeue's reason (Dependency, Resources, BeginTime, …)
  std::string exitCode;  // "0:0" when ended (exit code : signal)
};

// What squeue lists of these jobs (pending and running tasks, one entry each). Throws Error
// when squeue cannot run.
std::map<std::string, TaskState> queuedTasks(const std::vector<std::string>& jobs);

// What ended, from the job-completion file and sacct (either may know nothing): the latest
// record of each task.
std::map<std::string, TaskState> finishedTasks(const std::vector<std::string>& jobs);

// Parses squeue's `-o %i|%T|%r` lines and jobcomp/filetxt's lines (for the tests).
std::map<std::string, TaskState> parseQueue(const std::string& text);
std::map<std::string, TaskState> parseJobCompletions(const std::string& text,
                                                     const std::vector<std::string>& jobs);

}  // namespace tvm::farm
