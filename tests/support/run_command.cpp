#include "support/run_command.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "support/test_paths.h"

namespace tvm::test {

namespace {
std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}
}  // namespace

namespace {

// Forks and runs the program with stdout and stderr into the given files.
pid_t spawn(const std::vector<std::string>& arguments, const std::filesystem::path& outPath,
            const std::filesystem::path& errPath) {
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    const int out = ::open(outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int in = ::open("/dev/null", O_RDONLY);
    ::dup2(out, STDOUT_FILENO);
    ::dup2(err, STDERR_FILENO);
    ::dup2(in, STDIN_FILENO);
    std::vector<char*> argv;
    for (const auto& argument : arguments)
      argv.push_back(const_cast<char*>(argument.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    std::_Exit(127);
  }
  return pid;
}

int exitCodeOf(int status) {
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

CommandResult runCommand(const std::vector<std::string>& arguments) {
  ScratchDir scratch;
  const auto outPath = scratch / "stdout";
  const auto errPath = scratch / "stderr";
  const pid_t pid = spawn(arguments, outPath, errPath);
  int status = 0;
  ::waitpid(pid, &status, 0);
  CommandResult result;
  result.exitCode = exitCodeOf(status);
  result.out = slurp(outPath);
  result.err = slurp(errPath);
  return result;
}

struct RunningCommand::Files {
  ScratchDir scratch;
};

RunningCommand::RunningCommand(const std::vector<std::string>& arguments)
    : files_(std::make_unique<Files>()) {
  pid_ = spawn(arguments, files_->scratch / "stdout", files_->scratch / "stderr");
}

RunningCommand::~RunningCommand() {
  if (reaped_) return;
  ::kill(pid_, SIGKILL);
  ::waitpid(pid_, &status_, 0);
}

void RunningCommand::signal(int number) const {
  if (!reaped_) ::kill(pid_, number);
}

bool RunningCommand::finished() {
  if (reaped_) return true;
  reaped_ = ::waitpid(pid_, &status_, WNOHANG) == pid_;
  return reaped_;
}

CommandResult RunningCommand::wait() {
  if (!reaped_) {
    ::waitpid(pid_, &status_, 0);
    reaped_ = true;
  }
  CommandResult result;
  result.exitCode = exitCodeOf(status_);
  result.out = slurp(files_->scratch / "stdout");
  result.err = slurp(files_->scratch / "stderr");
  return result;
}

}  // namespace tvm::test
