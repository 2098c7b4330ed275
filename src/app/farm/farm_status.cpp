#include "app/farm/farm_status.h"

#include <fstream>

#include "pipeline/runs/segmented_run.h"

namespace tvm::farm {
namespace fs = std::filesystem;

const char* toString(SequenceState state) {
  switch (state) {
    case SequenceState::Queued:
      return "queued";
    case SequenceState::Running:
      return "running";
    case SequenceState::Tracked:
      return "tracked";
    case SequenceState::Done:
      return "done";
    case SequenceState::Failed:
      return "failed";
  }
  return "?";
}

SchedulerView schedulerView(const Farm& farm) {
  const std::vector<std::string> jobs = {farm.jobs.track, farm.jobs.segments, farm.jobs.stitch,
                                         farm.jobs.qa, farm.jobs.summary};
  std::vector<std::string> present;
  for (const std::string& job : jobs)
    if (!job.empty()) present.push_back(job);
  return {queuedTasks(present), finishedTasks(present)};
}

std::string failureLine(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last, error;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    last = line;
    if (line.rfind("tvm:", 0) == 0 || line.rfind("tvm farm: no line", 0) == 0 ||
        line.find("error:") != std::string::npos)
      error = line;
  }
  return error.empty() ? last : error;
}

namespace {

nlohmann::json readJson(const fs::path& file) {
  std::ifstream in(file);
  return in ? nlohmann::json::parse(in, nullptr, false) : nlohmann::json();
}

int exitCode(const fs::path& file) {
  std::ifstream in(file);
  int code = -1;
  return in >> code ? code : -1;
}

struct Task {
  std::string kind;  // track, segment, stitch, qa
  std::string job;
  size_t index;
  std::string key() const { return job + "_" + std::to_string(index); }
};

// Progress of the sequence's tracking: its own run, or the sum of its segments'.
void trackingProgress(const Farm& farm, const FarmSequence& s, SequenceStatus& out) {
  const nlohmann::json report = readJson(s.output / "tracking.json");
  if (report.is_object()) {
    out.framesDone = report.value("frames_done", size_t{0});
    out.frameCount = report.value("frame_count", size_t{0});
    return;
  }
  for (size_t k = 0; k < farm.segments; ++k) {
    const nlohmann::json segment = readJson(segmentFolder(s.output, k) / "tracking.json");
    if (!segment.is_object()) continue;
    out.framesDone += segment.value("frames_done", size_t{0});
    out.frameCount += segment.value("frame_count", size_t{0});
  }
}

// Why a task that is no longer queued did not succeed: its exit code and log, else what the
// scheduler recorded (TIMEOUT, NODE_FAIL, CANCELLED …).
std::string reasonOf(const Farm& farm, const Task& task, const SchedulerView& view) {
  const int code = exitCode(taskExitFile(farm, task.kind, task.index));
  const std::string line = failureLine(taskLog(farm, task.kind, task.index));
  const auto ended = view.finished.find(task.key());
  std::string reason = task.kind + " task " + task.key();
  if (ended != view.finished.end())
    reason += " " + ended->second.state + " (exit " + ended->second.exitCode + ")";
  else if (code >= 0)
    reason += " exited " + std::to_string(code);
  if (!line.empty()) reason += ": " + line;
  return reason;
}

bool isQueued(const SchedulerView& view, const Task& task, std::string& detail) {
  const auto q = view.queued.find(task.key());
  if (q == view.queued.end()) return false;
  detail = q->second.state == "RUNNING" ? "running" : "queued (" + q->second.reason + ")";
  return true;
}

}  // namespace

std::vector<SequenceStatus> farmStatus(const Farm& farm, const SchedulerView& view) {
  std::vector<SequenceStatus> out;
  for (size_t i = 0; i < farm.sequences.size(); ++i) {
    const FarmSequence& s = farm.sequences[i];
    SequenceStatus st;
    st.name = s.name;
    trackingProgress(farm, s, st);
    const nlohmann::json report = readJson(s.output / "tracking.json");
    const bool tracked = report.is_object() && report.value("complete", false);
    const Task qa{"qa", farm.jobs.qa, i};
    std::vector<Task> tracking;
    if (farm.segments > 1) {
      for (size_t k = 0; k < farm.segments; ++k)
        tracking.push_back({"segment", farm.jobs.segments, i * farm.segments + k});
      tracking.push_back({"stitch", farm.jobs.stitch, i});
    } else {
      tracking.push_back({"track", farm.jobs.track, i});
    }
    std::string detail;
    if (tracking.back().job.empty()) {  // written with --dry-run
      st.detail = "not submitted";
    } else if (tracked && fs::exists(farm.folder / "qa" / (s.name + ".json"))) {
      st.state = SequenceState::Done;
      st.detail = "done";
    } else if (tracked) {
      st.state = SequenceState::Tracked;
      st.detail = isQueued(view, qa, detail) ? "tracked, QA " + detail
                                             : "tracked, QA failed: " + reasonOf(farm, qa, view);
      if (!isQueued(view, qa, detail)) st.state = SequenceState::Failed;
    } else {
      bool running = false, queued = false;
      for (const Task& t : tracking) {
        if (!isQueued(view, t, detail)) continue;
        (detail == "running" ? running : queued) = true;
        if (!running) st.detail = detail;
      }
      if (running) {
        st.state = SequenceState::Running;
        st.detail = "running " + std::to_string(st.framesDone) + " of " +
                    (st.frameCount ? std::to_string(st.frameCount) : std::string("?")) + " frames";
      } else if (queued) {
        st.state = SequenceState::Queued;
      } else {
        st.state = SequenceState::Failed;
        const Task& last = tracking.back();
        st.detail = reasonOf(farm, last, view);
        for (const Task& t : tracking)  // the first task that says why
          if (exitCode(taskExitFile(farm, t.kind, t.index)) > 0) {
            st.detail = reasonOf(farm, t, view);
            break;
          }
      }
    }
    out.push_back(st);
  }
  return out;
}

nlohmann::json toJson(const SequenceStatus& s) {
  return {{"name", s.name},
          {"state", toString(s.state)},
          {"detail", s.detail},
          {"frames_done", s.framesDone},
          {"frame_count", s.frameCount}};
}

}  // namespace tvm::farm
