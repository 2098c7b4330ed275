#include "pipeline/formats/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <optional>

#include "pipeline/formats/hidden_temporaries.h"
#include "pipeline/formats/writer_lock.h"
#include "pipeline/model/error.h"

namespace tvm {

namespace {

std::string errnoText() {
  return std::strerror(errno);
}

// A new temporary beside `file`, created and locked: named by process and a counter, so two
// writers never share one, and a name a dead process left (pids are reused) is passed over.
struct Temporary {
  std::filesystem::path path;
  WriterLock lock;
};

Temporary createTemporary(const std::filesystem::path& file) {
  static std::atomic<unsigned> counter{0};  // writers on several threads
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::string suffix = std::to_string(::getpid()) + "-" + std::to_string(counter++);
    const std::filesystem::path path =
        file.parent_path() / temporaryFileName(file.filename().string(), suffix);
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0666);
    if (fd < 0) {
      if (errno == EEXIST || errno == EINTR) continue;
      throw Error(file.string() + ": cannot write (" + path.filename().string() + ": " +
                  errnoText() + ")");
    }
    // Only a cleaner that found it in the instant before the lock can take it: try another.
    if (std::optional<WriterLock> lock = WriterLock::tryAcquire(fd, path))
      return {path, std::move(*lock)};
  }
  throw Error(file.string() + ": cannot write (no free temporary name beside it)");
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& file, const std::string& bytes) {
  Temporary temporary = createTemporary(file);
  const auto failed = [&](const std::string& why) {
    ::unlink(temporary.path.c_str());
    return Error(file.string() + ": cannot write (" + why + ")");
  };
  const char* data = bytes.data();
  size_t left = bytes.size();
  while (left > 0) {
    const ssize_t written = ::write(temporary.lock.fd(), data, left);
    if (written < 0) {
      if (errno == EINTR) continue;
      throw failed(temporary.path.filename().string() + ": " + errnoText());
    }
    data += written;
    left -= static_cast<size_t>(written);
  }
  // Renamed while still locked: until then a cleaner must not take it for a dead writer's.
  if (::rename(temporary.path.c_str(), file.c_str()) != 0) throw failed(errnoText());
}

}  // namespace tvm
