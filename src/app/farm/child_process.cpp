#include "app/farm/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "pipeline/model/error.h"

namespace tvm::farm {
namespace fs = std::filesystem;
namespace {

int exitCodeOf(int status) {
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Forks and execs with the given descriptors as stdout and stderr (-1: inherited).
pid_t spawn(const std::vector<std::string>& arguments, int out, int err) {
  const std::optional<fs::path> program = findProgram(arguments.at(0));
  if (!program) throw Error(arguments[0] + ": not found on PATH");
  const std::string path = program->string();
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(path.c_str()));
  for (size_t i = 1; i < arguments.size(); ++i)
    argv.push_back(const_cast<char*>(arguments[i].c_str()));
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw Error(arguments[0] + ": cannot start (" + std::strerror(errno) + ")");
  if (pid == 0) {
    const int in = ::open("/dev/null", O_RDONLY);
    ::dup2(in, STDIN_FILENO);
    if (out >= 0) ::dup2(out, STDOUT_FILENO);
    if (err >= 0) ::dup2(err, STDERR_FILENO);
    ::execv(argv[0], argv.data());
    std::_Exit(127);
  }
  return pid;
}

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

std::optional<fs::path> findProgram(const std::string& program) {
  if (program.find('/') != std::string::npos) return fs::path(program);
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/local/bin:/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / program;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return std::nullopt;
}

fs::path selfExecutable() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw Error("cannot find this program's own path (/proc/self/exe)");
  return self;
}

ProcessOutput runProcess(const std::vector<std::string>& arguments) {
  char outName[] = "/tmp/tvm-process-out-XXXXXX";
  char errName[] = "/tmp/tvm-process-err-XXXXXX";
  const int out = ::mkstemp(outName), err = ::mkstemp(errName);
  if (out < 0 || err < 0)
    throw Error("cannot create a temporary file in /tmp for a program's output");
  ProcessOutput result;
  try {
    const pid_t pid = spawn(arguments, out, err);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    result.exitCode = exitCodeOf(status);
  } catch (...) {
    ::close(out), ::close(err), ::unlink(outName), ::unlink(errName);
    throw;
  }
  ::close(out), ::close(err);
  result.out = slurp(outName);
  result.err = slurp(errName);
  ::unlink(outName), ::unlink(errName);
  return result;
}

ChildProcess::ChildProcess(const std::vector<std::string>& arguments, const fs::path& log) {
  int fd = -1;
  if (!log.empty()) {
    fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd < 0) throw Error(log.string() + ": cannot write (" + std::strerror(errno) + ")");
  }
  try {
    pid_ = spawn(arguments, fd, fd);
  } catch (...) {
    if (fd >= 0) ::close(fd);
    throw;
  }
  if (fd >= 0) ::close(fd);
}

ChildProcess::~ChildProcess() {
  if (reaped_ || pid_ < 0) return;
  ::kill(pid_, SIGTERM);
  while (::waitpid(pid_, &status_, 0) < 0 && errno == EINTR) {
  }
}

bool ChildProcess::finished() {
  if (!reaped_) reaped_ = ::waitpid(pid_, &status_, WNOHANG) == pid_;
  return reaped_;
}

int ChildProcess::wait() {
  while (!reaped_) {
    if (::waitpid(pid_, &status_, 0) == pid_)
      reaped_ = true;
    else if (errno != EINTR)
      break;
  }
  return exitCodeOf(status_);
}

void ChildProcess::signal(int number) const {
  if (!reaped_) ::kill(pid_, number);
}

}  // namespace tvm::farm
