#pragma once
// A farm submission's folder (tvm farm submit --out): what was submitted and where every
// sequence's results go. farm.json records the submission; tasks.txt gives each array task its
// sequence (one line per sequence: input, output, name, tab-separated); jobs/ holds the job
// scripts as submitted; tracked/<name> the tracked copies; qa/<name>.json and .html the QA;
// logs/ the jobs' output; state/<job>_<task>.exit each task's exit code; index.json and
// index.txt the summary.
#include <filesystem>
#include <string>
#include <vector>

namespace tvm::farm {

struct FarmSequence {
  std::string name;              // unique in the farm: the folder's name, numbered on a clash
  std::filesystem::path input;   // absolute
  std::filesystem::path output;  // <farm>/tracked/<name>
};

// Job ids as the scheduler gave them; empty when the submission has no such job.
struct FarmJobs {
  std::string track, segments, stitch, qa, summary;
};

struct Farm {
  std::filesystem::path folder;  // absolute
  std::string engine = "slurm";
  std::string partition, timeLimit;
  std::filesystem::path tvm;  // the program the jobs run
  std::vector<std::string> trackOptions;
  size_t segments = 1, overlap = 4;  // segments > 1: one array task per segment
  int cpusPerTask = 1;
  std::vector<FarmSequence> sequences;
  FarmJobs jobs;
};

// Sequences for the inputs, named after their folders (a second `walk` becomes `walk-2`).
std::vector<FarmSequence> farmSequences(const std::vector<std::filesystem::path>& inputs,
                                        const std::filesystem::path& farm);

// One folder per line of `file`; blank lines and lines starting with # are skipped, relative
// paths are relative to the file's folder. Throws Error naming the file and line of a folder
// that does not exist.
std::vector<std::filesystem::path> readSequenceList(const std::filesystem::path& file);

// farm.json, written atomically; read back with every field. Throws Error naming the file.
void writeFarm(const Farm& farm);
Farm readFarm(const std::filesystem::path& folder);

// tasks.txt (atomically). Throws Error when a path holds a tab or a line break.
void writeTasksFile(const Farm& farm);

// Where a task's log and exit code are: kind is track, segment, stitch or qa.
std::filesystem::path taskLog(const Farm& farm, const std::string& kind, size_t task);
std::filesystem::path taskExitFile(const Farm& farm, const std::string& kind, size_t task);

}  // namespace tvm::farm
