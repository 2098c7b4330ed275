// `tvm` exits as tvm(1) says (EXIT STATUS): 1 for a file or value error, 2 for a usage
// error (CLI11's own codes are 100 and up).
#include <gtest/gtest.h>

#include "support/run_command.h"

namespace tvm {
namespace {

using test::runCommand;

TEST(CliExitStatus, UsageErrorsExitWithTwo) {
  const auto unknown = runCommand({TVM_CLI, "info", "--no-such-option", "x"});
  EXPECT_EQ(unknown.exitCode, 2) << unknown.err;
  const auto missing = runCommand({TVM_CLI, "info"});
  EXPECT_EQ(missing.exitCode, 2) << missing.err;
  const auto noCommand = runCommand({TVM_CLI});
  EXPECT_EQ(noCommand.exitCode, 2) << noCommand.err;
  const auto badNumber = runCommand({TVM_CLI, "synth", "out", "--frames", "many"});
  EXPECT_EQ(badNumber.exitCode, 2) << badNumber.err;
}

TEST(CliExitStatus, FileErrorsExitWithOne) {
  const auto result = runCommand({TVM_CLI, "info", "/nonexistent/tvm-sequence"});
  EXPECT_EQ(result.exitCode, 1) << result.err;
  EXPECT_NE(result.err.find("/nonexistent/tvm-sequence"), std::string::npos) << result.err;
}

}  // namespace
}  // namespace tvm
