#pragma once
// Programs `tvm` runs itself: its own segment workers (tvm track --segments) and a
// scheduler's commands (sbatch, squeue, scontrol). Each is run by execv with an argument
// list — never through a shell — the program found on PATH by this file, not by exec*p.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace tvm::farm {

// The absolute path of `program` on PATH (a name with a slash is taken as it is), or none.
std::optional<std::filesystem::path> findProgram(const std::string& program);

// This executable (/proc/self/exe), for starting workers of the same build.
std::filesystem::path selfExecutable();

struct ProcessOutput {
  int exitCode = -1;  // 128 + signal when killed by one
  std::string out, err;
};

// Runs arguments[0] (found on PATH) to its end, capturing both outputs. Throws Error naming
// the program when it cannot be found or started.
ProcessOutput runProcess(const std::vector<std::string>& arguments);

// A worker started in the background, its output going to a log file (or inherited).
class ChildProcess {
 public:
  ChildProcess(const std::vector<std::string>& arguments, const std::filesystem::path& log = {});
  ~ChildProcess();  // sends SIGTERM and reaps it when still running
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  bool finished();  // without waiting
  int wait();       // its exit code
  void signal(int number) const;

 private:
  int pid_ = -1;
  int status_ = 0;
  bool reaped_ = false;
};

}  // namespace tvm::farm
