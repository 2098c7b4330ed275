// Files replaced all at once (formats/atomic_file.h): the temporary beside the file is
// created exclusively with a random name and the user's umask, so nothing planted under a
// predictable name is written through, and writers in one process never share it.
#include "pipeline/formats/atomic_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <iterator>
#include <thread>
#include <vector>

#include "pipeline/model/error.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

namespace fs = std::filesystem;

std::string contentOf(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::vector<std::string> entries(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(folder))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Restores the process's umask when the test ends.
struct UmaskScope {
  explicit UmaskScope(mode_t mask) : previous(::umask(mask)) {}
  ~UmaskScope() { ::umask(previous); }
  mode_t previous;
};

TEST(FormatsAtomicFile, ReplacesTheFileAndLeavesNoTemporary) {
  test::ScratchDir dir;
  writeFileAtomically(dir / "a.json", "first");
  writeFileAtomically(dir / "a.json", "second, longer");
  EXPECT_EQ(contentOf(dir / "a.json"), "second, longer");
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"a.json"});
}

// The temporary used to be ".<name>.tmp-<pid>", opened with O_TRUNC: a symbolic link planted
// there by anyone who can write into the folder was followed, and its target overwritten.
TEST(FormatsAtomicFile, ALinkPlantedUnderThePredictableNameIsNotWrittenThrough) {
  test::ScratchDir dir;
  fs::create_directories(dir / "out");
  std::ofstream(dir / "victim.txt") << "keep me";
  fs::create_symlink(dir / "victim.txt",
                     dir / "out" / (".edits.json.tmp-" + std::to_string(::getpid())));
  writeFileAtomically(dir / "out" / "edits.json", "{}");
  EXPECT_EQ(contentOf(dir / "victim.txt"), "keep me");
  EXPECT_EQ(contentOf(dir / "out" / "edits.json"), "{}");
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(dir / "out" / "edits.json")));
}

TEST(FormatsAtomicFile, PermissionsFollowTheUmask) {
  test::ScratchDir dir;
  for (const auto& [mask, expected] :
       {std::pair<mode_t, mode_t>{022, 0644}, {027, 0640}, {077, 0600}}) {
    const UmaskScope scope(mask);
    const fs::path file = dir / ("m" + std::to_string(mask));
    writeFileAtomically(file, "x");
    struct stat info {};
    ASSERT_EQ(::stat(file.c_str(), &info), 0);
    EXPECT_EQ(info.st_mode & 0777, expected) << "umask " << std::oct << mask;
  }
}

// Threads of one process shared ".<name>.tmp-<pid>": one's rename took the other's file, and
// the other failed (or renamed a mix of both).
TEST(FormatsAtomicFile, ConcurrentWritersInOneProcessEachWriteAWholeFile) {
  test::ScratchDir dir;
  const fs::path file = dir / "state.bin";
  std::vector<std::string> contents;
  for (int t = 0; t < 4; ++t)
    contents.push_back(std::string(200000, static_cast<char>('a' + t)));
  std::vector<std::string> failures(contents.size());
  std::vector<std::thread> threads;
  for (size_t t = 0; t < contents.size(); ++t)
    threads.emplace_back([&, t] {
      try {
        for (int i = 0; i < 40; ++i)
          writeFileAtomically(file, contents[t]);
      } catch (const Error& e) {
        failures[t] = e.what();
      }
    });
  for (std::thread& thread : threads)
    thread.join();
  for (const std::string& failure : failures)
    EXPECT_EQ(failure, "");
  EXPECT_THAT(contents, ::testing::Contains(contentOf(file)));
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"state.bin"});
}

TEST(FormatsAtomicFile, AMissingFolderIsAnErrorNamingTheFile) {
  test::ScratchDir dir;
  try {
    writeFileAtomically(dir / "missing" / "a.json", "x");
    ADD_FAILURE() << "expected a tvm::Error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("a.json"));
  }
}

}  // namespace
}  // namespace tvm
