#pragma once
// Where every sequence of a farm submission is: from the scheduler's view of its tasks
// (slurm.h) and the folders' own progress (tracking.json's frames, the QA files, the exit
// codes and logs the job scripts leave), so it works without accounting and after the
// scheduler has forgotten the jobs.
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/farm/farm_folder.h"
#include "app/farm/slurm.h"

namespace tvm::farm {

enum class SequenceState { Queued, Running, Tracked, Done, Failed };
const char* toString(SequenceState state);

struct SequenceStatus {
  std::string name;
  SequenceState state = SequenceState::Queued;
  std::string detail;  // "running 12 of 600 frames", "queued (Dependency)", the failure's reason
  size_t framesDone = 0, frameCount = 0;
};

struct SchedulerView {
  std::map<std::string, TaskState> queued, finished;
};

// The scheduler's view of the farm's jobs (squeue, jobcomp, sacct).
SchedulerView schedulerView(const Farm& farm);

std::vector<SequenceStatus> farmStatus(const Farm& farm, const SchedulerView& view);

nlohmann::json toJson(const SequenceStatus& status);

// The last line of a task's log that says what went wrong ("tvm: …"), or its last line.
std::string failureLine(const std::filesystem::path& log);

}  // namespace tvm::farm
