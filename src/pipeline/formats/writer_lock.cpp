#include "pipeline/formats/writer_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <utility>

#include "pipeline/model/error.h"

namespace tvm {

std::optional<WriterLock> WriterLock::tryAcquire(const std::filesystem::path& path) {
  // O_RDONLY is enough for flock, on a folder too; O_NOFOLLOW: a symlink is never a writer's.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK);
  if (fd < 0) {
    if (errno == ENOENT || errno == ELOOP) return std::nullopt;
    throw Error(path.string() + ": cannot open to lock (" + std::strerror(errno) + ")");
  }
  return tryAcquire(fd, path);
}

std::optional<WriterLock> WriterLock::tryAcquire(int fd, const std::filesystem::path& path) {
  WriterLock lock(fd);
  while (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    if (errno == EINTR) continue;
    if (errno == EWOULDBLOCK) return std::nullopt;
    throw Error(path.string() + ": cannot lock (" + std::strerror(errno) + ")");
  }
  // Locked; but the path may have been removed or replaced between opening and locking (a
  // cleaner removes a temporary while it holds the lock), and then this lock guards nothing.
  if (!lock.stillAt(path)) return std::nullopt;
  return lock;
}

WriterLock::WriterLock(WriterLock&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}

WriterLock& WriterLock::operator=(WriterLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

WriterLock::~WriterLock() {
  if (fd_ >= 0) ::close(fd_);
}

bool WriterLock::stillAt(const std::filesystem::path& path) const {
  struct stat held {
  }, named{};
  if (::fstat(fd_, &held) != 0 || ::lstat(path.c_str(), &named) != 0) return false;
  return held.st_dev == named.st_dev && held.st_ino == named.st_ino && held.st_nlink > 0;
}

}  // namespace tvm
