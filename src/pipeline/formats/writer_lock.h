#pragma once
// The exclusive lock (flock) a writer holds on its hidden temporary — a file it is writing or
// a partial folder it is filling — from the moment it exists until it is renamed into place
// or removed. The kernel drops the lock when the process ends, however it ends (SIGKILL
// included, and no lock survives a reboot), so a temporary that nobody holds a lock on was
// provably left behind by a writer that is gone: hidden_temporaries.h removes those.
#include <filesystem>
#include <optional>

namespace tvm {

class WriterLock {
 public:
  // Opens `path` (a file or a folder, never through a symlink) and locks it without waiting.
  // nullopt when another process holds the lock or the path is gone (or was replaced) by
  // the time it is locked. Throws Error naming the path on any other failure.
  static std::optional<WriterLock> tryAcquire(const std::filesystem::path& path);
  // Locks the open descriptor `fd` of `path` (the lock takes it over, closing it when it
  // cannot lock); nullopt and Error as above.
  static std::optional<WriterLock> tryAcquire(int fd, const std::filesystem::path& path);

  WriterLock(WriterLock&& other) noexcept;
  WriterLock& operator=(WriterLock&& other) noexcept;
  WriterLock(const WriterLock&) = delete;
  WriterLock& operator=(const WriterLock&) = delete;
  ~WriterLock();  // closing the descriptor releases the lock

  int fd() const { return fd_; }
  // Whether `path` still names the locked file or folder (not removed or replaced since).
  bool stillAt(const std::filesystem::path& path) const;

 private:
  explicit WriterLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace tvm
