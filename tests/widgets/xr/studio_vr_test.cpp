// `tvm-studio --vr --vr-seconds N` as a script runs it (a process): with the test runtime it
// shows the folder in VR, leaves after N seconds and exits 0, under the core validation
// layer; with XR_RUNTIME_JSON naming nothing it says which runtime is missing and exits 1;
// a --vr-scale it cannot read is an error naming it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "support/run_command.h"
#include "support/test_paths.h"
#include "widgets/sample_sequence.h"

namespace tvm {
namespace {

using ::testing::HasSubstr;

// The studio with its settings and data in `home`, not the user's, and only the given XR
// variables (none inherited from the test process).
std::vector<std::string> studio(const std::filesystem::path& home,
                                const std::vector<std::string>& xr,
                                const std::vector<std::string>& arguments) {
  std::vector<std::string> command = {"/usr/bin/env",
                                      "-u",
                                      "XR_RUNTIME_JSON",
                                      "-u",
                                      "XR_ENABLE_API_LAYERS",
                                      "QT_QPA_PLATFORM=xcb",
                                      "XDG_CONFIG_HOME=" + (home / "config").string(),
                                      "XDG_DATA_HOME=" + (home / "data").string()};
  command.insert(command.end(), xr.begin(), xr.end());
  command.push_back(TVM_STUDIO);
  command.insert(command.end(), arguments.begin(), arguments.end());
  return command;
}

TEST(StudioVr, VrSecondsLeavesVrAndExitsZeroWithTheTestRuntime) {
  test::ScratchDir dir;
  test::SphereSequenceOptions options;
  options.frames = 3;
  test::writeSequenceFolder(test::makeSphereSequence(options), dir / "spheres");
  std::filesystem::create_directories(dir / "out");
  std::ofstream(dir / "script.txt") << "pose head 0 0 1.6 2 0 0 0 1\n";
  const auto r =
      test::runCommand(studio(dir.path(),
                              {std::string("XR_RUNTIME_JSON=") + TVM_XR_TEST_RUNTIME_JSON,
                               "XR_ENABLE_API_LAYERS=XR_APILAYER_LUNARG_core_validation",
                               "XR_CORE_VALIDATION_EXPORT_TYPE=text",
                               "XR_CORE_VALIDATION_FILE_NAME=" + (dir / "validation.txt").string(),
                               "TVM_XR_TEST_SCRIPT=" + (dir / "script.txt").string(),
                               "TVM_XR_TEST_OUTPUT=" + (dir / "out").string()},
                              {"--vr", "--vr-seconds", "1.5", (dir / "spheres").string()}));
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("runtime TVM Studio test runtime"));
  EXPECT_THAT(r.err, HasSubstr("FOCUSED"));
  EXPECT_THAT(r.err, HasSubstr("back to the desktop: the VR session ended"));
  // It was in VR: the runtime read back eye images.
  const std::string frames = test::fileBytes(dir / "out" / "frames.log");
  EXPECT_GT(std::count(frames.begin(), frames.end(), '\n'), 4) << frames;
  EXPECT_EQ(test::fileBytes(dir / "validation.txt"), "");
}

TEST(StudioVr, VrSecondsExitsOneWithTheMessageWhenNoRuntimeIsThere) {
  test::ScratchDir dir;
  const auto r =
      test::runCommand(studio(dir.path(), {"XR_RUNTIME_JSON=/nonexistent/openxr/runtime.json"},
                              {"--vr", "--vr-seconds", "1"}));
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("/nonexistent/openxr/runtime.json"));
  EXPECT_THAT(r.err, HasSubstr("Monado"));
  EXPECT_THAT(r.err, HasSubstr("SteamVR"));
  EXPECT_THAT(r.err, HasSubstr("XR_RUNTIME_JSON"));
}

TEST(StudioVr, AVrScaleThatIsNoneOfItsWordsIsRefusedNamingThem) {
  test::ScratchDir dir;
  const auto r = test::runCommand(studio(dir.path(), {}, {"--vr-scale", "tall"}));
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("--vr-scale tall"));
  EXPECT_THAT(r.err, HasSubstr("auto, true or a height in metres"));
}

}  // namespace
}  // namespace tvm
