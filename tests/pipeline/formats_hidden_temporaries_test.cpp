// Hidden temporaries beside what a writer writes: a killed writer's are removed by the next
// save beside them, a live writer's never, and nothing else is touched.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

#include "pipeline/formats/atomic_file.h"
#include "pipeline/formats/hidden_temporaries.h"
#include "pipeline/formats/sequence_writer.h"
#include "pipeline/formats/writer_lock.h"
#include "pipeline/model/error.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

namespace fs = std::filesystem;

void writeText(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

Sequence oneTriangle() {
  Sequence s;
  s.fps = 25;
  s.layout = FolderLayout::Subfolders;
  Frame f;
  f.vertices.resize(3, 3);
  f.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  f.triangles.resize(1, 3);
  f.triangles << 0, 1, 2;
  s.frames.push_back(f);
  return s;
}

// A child process that takes the writer's lock on `path` and waits: a live writer, until the
// test kills it with SIGKILL as a user's kill would.
class LockingChild {
 public:
  explicit LockingChild(const fs::path& path) {
    int ready[2];
    if (::pipe(ready) != 0) throw std::runtime_error("pipe failed");
    pid_ = ::fork();
    if (pid_ == 0) {
      ::close(ready[0]);
      const auto lock = WriterLock::tryAcquire(path);
      const char answer = lock ? 'y' : 'n';
      (void)!::write(ready[1], &answer, 1);
      for (;;)
        ::pause();
    }
    ::close(ready[1]);
    char answer = 0;
    locked_ = ::read(ready[0], &answer, 1) == 1 && answer == 'y';
    ::close(ready[0]);
  }
  ~LockingChild() { kill(); }
  bool locked() const { return locked_; }
  void kill() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }

 private:
  pid_t pid_ = -1;
  bool locked_ = false;
};

TEST(HiddenTemporaries, NamesAreRecognisedExactly) {
  EXPECT_EQ(partialFolderName("out", "0a1b2c"), ".out.partial-0a1b2c");
  EXPECT_EQ(temporaryFileName("edits.json", "12-3"), ".edits.json.tmp-12-3");
  EXPECT_TRUE(isPartialFolderName(".out.partial-0a1b2c"));
  EXPECT_TRUE(isPartialFolderName(".a.partial-b.partial-ffffff"));
  EXPECT_FALSE(isPartialFolderName("out.partial-0a1b2c"));    // not hidden
  EXPECT_FALSE(isPartialFolderName("..partial-0a1b2c"));      // no name
  EXPECT_FALSE(isPartialFolderName(".out.partial-0A1B2C"));   // not ours: upper case
  EXPECT_FALSE(isPartialFolderName(".out.partial-0a1b2"));    // five digits
  EXPECT_FALSE(isPartialFolderName(".out.partial-0a1b2c3"));  // seven
  EXPECT_TRUE(isTemporaryFileName(".edits.json.tmp-123"));    // the older form
  EXPECT_TRUE(isTemporaryFileName(".edits.json.tmp-123-4"));
  EXPECT_FALSE(isTemporaryFileName(".edits.json.tmp-"));
  EXPECT_FALSE(isTemporaryFileName(".edits.json.tmp-12x"));
  EXPECT_FALSE(isTemporaryFileName(".edits.json.tmp-1-2-3"));
  EXPECT_FALSE(isTemporaryFileName("edits.json.tmp-123"));
}

TEST(HiddenTemporaries, RemovesWhatADeadWriterLeftAndNothingElse) {
  test::ScratchDir dir;
  // A killed save's partial folder (nobody holds it) and a killed write's temporary file.
  writeText(dir / ".out.partial-00beef" / "meshes" / "mesh_0000.obj", std::string(1000, 'v'));
  writeText(dir / ".tracking.json.tmp-4242-0", "{");
  // Things that only look alike, and a user's files.
  writeText(dir / "out.partial-00beef" / "keep.txt", "a user's folder");
  writeText(dir / ".out.partial-00BEEF" / "keep.txt", "not ours");
  writeText(dir / ".out.partial-abcdef", "a file, not a folder");
  writeText(dir / "notes.txt", "keep");
  fs::create_directory(dir / "elsewhere");
  fs::create_directory_symlink(dir / "elsewhere", dir / ".link.partial-123456");

  const std::vector<RemovedTemporary> removed = removeStaleTemporaries(dir.path());
  ASSERT_EQ(removed.size(), 2u);
  EXPECT_FALSE(fs::exists(dir / ".out.partial-00beef"));
  EXPECT_FALSE(fs::exists(dir / ".tracking.json.tmp-4242-0"));
  for (const RemovedTemporary& r : removed) {
    if (r.path.filename() == ".out.partial-00beef") {
      EXPECT_EQ(r.bytes, 1000u);
    }
  }
  for (const char* kept : {"out.partial-00beef/keep.txt", ".out.partial-00BEEF/keep.txt",
                           ".out.partial-abcdef", "notes.txt", "elsewhere", ".link.partial-123456"})
    EXPECT_TRUE(fs::exists(fs::symlink_status(dir / kept))) << kept << " was removed";
}

TEST(HiddenTemporaries, LeavesALiveWritersFolderUntilItIsKilled) {
  test::ScratchDir dir;
  const fs::path partial = dir / ".out.partial-123abc";
  writeText(partial / "settings.xml", "<fps>30</fps>");
  LockingChild writer(partial);
  ASSERT_TRUE(writer.locked()) << partial << ": the child could not lock it";
  EXPECT_TRUE(removeStaleTemporaries(dir.path()).empty());
  EXPECT_TRUE(fs::exists(partial / "settings.xml")) << "a live writer's folder was removed";
  writer.kill();  // SIGKILL: the kernel drops its lock
  EXPECT_EQ(removeStaleTemporaries(dir.path()).size(), 1u);
  EXPECT_FALSE(fs::exists(partial));
}

TEST(HiddenTemporaries, SavingBesideAKilledSaveRemovesItsPartialFolder) {
  test::ScratchDir dir;
  writeText(dir / ".earlier_20260101-000000.partial-c0ffee" / "meshes" / "mesh_0000.obj", "v");
  const fs::path live = dir / ".other.partial-0face0";
  writeText(live / "settings.xml", "");
  LockingChild other(live);
  ASSERT_TRUE(other.locked());

  saveSequence(oneTriangle(), dir / "saved", {});
  EXPECT_TRUE(fs::exists(dir / "saved" / "meshes" / "mesh_0000.obj"));
  EXPECT_FALSE(fs::exists(dir / ".earlier_20260101-000000.partial-c0ffee"));
  EXPECT_TRUE(fs::exists(live / "settings.xml")) << "another live save's folder was removed";
  // The save's own partial folder is gone too: renamed into place.
  for (const auto& entry : fs::directory_iterator(dir.path()))
    EXPECT_FALSE(isPartialFolderName(entry.path().filename().string()) && entry.path() != live)
        << entry.path();
}

TEST(HiddenTemporaries, AnAtomicWriteLeavesNoTemporary) {
  test::ScratchDir dir;
  writeFileAtomically(dir / "a.json", "{}\n");
  writeFileAtomically(dir / "a.json", "{\"b\": 1}\n");
  std::ifstream in(dir / "a.json");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(text, "{\"b\": 1}\n");
  size_t entries = 0;
  for (const auto& entry : fs::directory_iterator(dir.path())) {
    ++entries;
    EXPECT_EQ(entry.path().filename(), "a.json");
  }
  EXPECT_EQ(entries, 1u);
}

TEST(HiddenTemporaries, AnAtomicWriteIntoAMissingFolderNamesTheFile) {
  test::ScratchDir dir;
  try {
    writeFileAtomically(dir / "missing" / "a.json", "{}");
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("a.json"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tvm
