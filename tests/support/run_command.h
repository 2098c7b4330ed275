#pragma once
// Runs a program as a user would (a real process), capturing its output and exit code.
#include <memory>
#include <string>
#include <vector>

namespace tvm::test {

struct CommandResult {
  int exitCode = -1;
  std::string out;
  std::string err;
};

CommandResult runCommand(const std::vector<std::string>& arguments);

// A program started in the background, for tests that signal it while it runs (Ctrl-C).
class RunningCommand {
 public:
  explicit RunningCommand(const std::vector<std::string>& arguments);
  ~RunningCommand();  // kills and reaps it when still running
  RunningCommand(const RunningCommand&) = delete;
  RunningCommand& operator=(const RunningCommand&) = delete;

  void signal(int number) const;
  bool finished();  // without waiting
  CommandResult wait();

 private:
  struct Files;
  int pid_ = -1;
  int status_ = 0;
  bool reaped_ = false;
  std::unique_ptr<Files> files_;
};

}  // namespace tvm::test
