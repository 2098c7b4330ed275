// `tvm --version` and `tvm-studio --version` print the build's one version (the project
// version, then +git<date>.<hash> in a git checkout), the one the package carries; the
// workstation answers without a display.
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "support/run_command.h"
#include "tvm_version.h"

namespace tvm {
namespace {

using test::runCommand;

TEST(Version, IsTheProjectVersionWithTheCommit) {
  const std::string version = TVM_VERSION;
  const std::string project = TVM_PROJECT_VERSION;
  ASSERT_EQ(version.rfind(project, 0), 0u)
      << "tvm_version.h: '" << version << "' does not start with the project version " << project;
  const std::string rest = version.substr(project.size());
  EXPECT_TRUE(rest.empty() || std::regex_match(rest, std::regex(R"(\+git[0-9]{8}\.[0-9a-f]{7,})")))
      << "tvm_version.h: '" << version << "' (expected " << project << " or " << project
      << "+gitYYYYMMDD.<hash>)";
}

TEST(Version, TvmPrintsIt) {
  const auto result = runCommand({TVM_CLI, "--version"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_EQ(result.out, "tvm " TVM_VERSION "\n");
}

#ifdef TVM_STUDIO  // not in builds without the workstation (the sanitizer presets)
TEST(Version, TvmStudioPrintsItWithoutADisplay) {
  // env -u DISPLAY: the answer must not need an X server (ssh, a package check in a chroot).
  const auto result = runCommand({"/usr/bin/env", "-u", "DISPLAY", "-u", "WAYLAND_DISPLAY",
                                  "QT_QPA_PLATFORM=xcb", TVM_STUDIO, "--version"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_EQ(result.out, "TVM Studio " TVM_VERSION "\n");
}
#endif

}  // namespace
}  // namespace tvm
