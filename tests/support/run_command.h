#pragma once
// Runs a program as a user would (a real process), capturing its output and exit code.
#include <string>
#include <vector>

namespace tvm::test {

struct CommandResult {
  int exitCode = -1;
  std::string out;
  std::string err;
};

CommandResult runCommand(const std::vector<std::string>& arguments);

}  // namespace tvm::test
