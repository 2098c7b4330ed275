// `tvm info` as a user runs it: a real process on real folders.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "support/crash_reproducers.h"
#include "support/run_command.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

using test::runCommand;
using ::testing::HasSubstr;

nlohmann::json infoJson(const std::filesystem::path& folder) {
  const auto result = runCommand({TVM_CLI, "info", folder.string(), "--json"});
  EXPECT_EQ(result.exitCode, 0) << result.err;
  return nlohmann::json::parse(result.out);
}

TEST(CliInfo, GearsMatchesTheDataReadme) {
  TVM_REQUIRE_SHARED(gears, "gears");
  const auto info = infoJson(gears);
  EXPECT_EQ(info["frames"], 101);
  EXPECT_EQ(info["vertices"]["min"], 11890);
  EXPECT_EQ(info["vertices"]["max"], 12104);
  EXPECT_EQ(info["connectivity_changes"], true);
  EXPECT_EQ(info["boundary_edges"]["max"], 0);
  EXPECT_EQ(info["watertight"], true);
  EXPECT_EQ(info["centers_per_frame"], 0);
  EXPECT_GT(info["bytes_on_disk"].get<double>(), 80e6);
}

TEST(CliInfo, PentHasItsThousandCenters) {
  TVM_REQUIRE_SHARED(pent, "pent");
  const auto info = infoJson(pent);
  EXPECT_EQ(info["frames"], 50);
  EXPECT_EQ(info["vertices"]["min"], 1702);
  EXPECT_EQ(info["vertices"]["max"], 1922);
  EXPECT_EQ(info["centers_per_frame"], 1000);
  // The prism's circumradius is ~0.5 about the y axis, so |x|,|z| stay within it.
  EXPECT_LT(info["bounds"]["max"][0].get<double>(), 0.51);
  EXPECT_GT(info["bounds"]["min"][2].get<double>(), -0.51);
}

TEST(CliInfo, HumanOutputNamesTheEssentials) {
  TVM_REQUIRE_SHARED(prism, "prism");
  const auto result = runCommand({TVM_CLI, "info", prism.string()});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_THAT(result.out, HasSubstr("frames                50 at 30 fps"));
  EXPECT_THAT(result.out, HasSubstr("vertices per frame    10\n"));
  EXPECT_THAT(result.out, HasSubstr("constant"));
}

TEST(CliInfo, MissingFolderFailsWithItsName) {
  test::ScratchDir scratch;
  const auto missing = scratch / "no-such-sequence";
  const auto result = runCommand({TVM_CLI, "info", missing.string()});
  EXPECT_EQ(result.exitCode, 1);
  EXPECT_THAT(result.err, HasSubstr("no-such-sequence"));
}

// Issue 17: a 16-byte OFF file made `tvm info` abort (std::bad_alloc, signal 6). Every input
// that once crashed a reader exits 1 with a message naming the file and what was expected.
TEST(CliInfo, CrashReproducersFailWithAMessageNotAnAbort) {
  for (const test::CrashReproducer& reproducer : test::crashReproducers()) {
    SCOPED_TRACE(reproducer.name);
    test::ScratchDir scratch;
    test::writeReproducer(reproducer, scratch / "seq");
    const auto result = runCommand({TVM_CLI, "info", (scratch / "seq").string()});
    EXPECT_EQ(result.exitCode, 1) << result.err;
    EXPECT_THAT(result.err, HasSubstr(reproducer.badFile));
    EXPECT_THAT(result.err, HasSubstr(reproducer.expected));
  }
}

TEST(CliInfo, MalformedObjFailsNamingFileAndLine) {
  test::ScratchDir scratch;
  std::filesystem::create_directories(scratch / "seq/meshes");
  std::ofstream(scratch / "seq/meshes/frame_1.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  std::ofstream(scratch / "seq/meshes/frame_2.obj") << "v 0 0 0\nv 1 zero 0\nv 0 1 0\nf 1 2 3\n";
  const auto result = runCommand({TVM_CLI, "info", (scratch / "seq").string()});
  EXPECT_EQ(result.exitCode, 1);
  EXPECT_THAT(result.err, HasSubstr("frame_2.obj"));
  EXPECT_THAT(result.err, HasSubstr("2"));
  EXPECT_THAT(result.err, HasSubstr("zero"));
}

// Bytes on disk are the sequence's own files (with the material library and texture a mesh
// names); a stray archive beside them, notes in meshes/ and centers/ do not count. The folder is
// the reference tracker's output (no transforms for frame 0), whose warning reaches stderr.
TEST(CliInfo, BytesOnDiskCountTheSequencesOwnFiles) {
  test::ScratchDir scratch;
  const auto seq = scratch / "seq";
  const auto write = [](const std::filesystem::path& file, const std::string& text) {
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
  };
  const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  const std::string identity = "1 0 0 0 1 0 0 0 1 0 0 0\n1 0 0 0 1 0 0 0 1 0 0 0\n";
  const std::vector<std::pair<std::string, std::string>> own = {
      {"meshes/frame_1.obj", "mtllib m.mtl\n" + triangle},
      {"meshes/m.mtl", "newmtl a\nmap_Kd textures/a.png\n"},
      {"meshes/textures/a.png", "an image"},
      {"meshes/frame_2.obj", triangle + "\n"},
      {"centers/a_res_2_1.xyz", "0 0 0\n0.1 0.1 0\n"},
      {"centers/a_res_2_2.xyz", "0 0 0\n0.2 0.1 0\n"},
      {"centers/a_transform_2_2.txt", identity},
      {"settings.xml", "<settings><fps>24</fps></settings>\n"},
      {"tracking.json", "{\"complete\": true}\n"},
      {"edits.json", "{}\n"}};
  uintmax_t expected = 0;
  for (const auto& [name, text] : own) {
    write(seq / name, text);
    expected += text.size();
  }
  write(seq / "scans.zip", std::string(1 << 20, 'x'));
  write(seq / "meshes" / "readme.txt", std::string(1000, 'y'));
  write(seq / "centers" / "notes.txt", std::string(1000, 'z'));

  const auto result = runCommand({TVM_CLI, "info", seq.string(), "--json"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const auto info = nlohmann::json::parse(result.out);
  EXPECT_EQ(info["bytes_on_disk"].get<uintmax_t>(), expected);
  EXPECT_EQ(info["has_center_transforms"], true);
  ASSERT_EQ(info["warnings"].size(), 1u) << info["warnings"].dump();
  EXPECT_THAT(info["warnings"][0].get<std::string>(), HasSubstr("no transform file for frame 0"));

  const auto human = runCommand({TVM_CLI, "info", seq.string()});
  ASSERT_EQ(human.exitCode, 0) << human.err;
  EXPECT_THAT(human.out, HasSubstr("bytes on disk         " + std::to_string(expected) + " "));
  EXPECT_THAT(human.err, HasSubstr("warning: "));
  EXPECT_THAT(human.err, HasSubstr("frame 0's transforms are identity"));
}

}  // namespace
}  // namespace tvm
