#include "pipeline/formats/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <random>

#include "pipeline/model/error.h"

namespace tvm {

namespace {

// A new, empty file beside `file`, opened for writing. Hidden (the loader skips dot files)
// and random, created exclusively (O_EXCL): never an existing file, nor whatever a symbolic
// link planted under a predictable name points to, and never shared with another writer
// (the pid alone was shared by threads). Mode 0666 less the user's umask, as any file the
// program writes (mkstemp's 0600 would make the result private whatever the umask says).
int createTemporary(const std::filesystem::path& file, std::filesystem::path& temporary) {
  std::random_device device;
  for (int attempt = 0; attempt < 100; ++attempt) {
    char suffix[16];
    std::snprintf(suffix, sizeof suffix, "%08x", static_cast<unsigned>(device()));
    std::string name(1, '.');
    name.append(file.filename().string()).append(".tmp-").append(suffix);
    temporary = file.parent_path() / name;
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) return fd;
    if (errno != EEXIST)
      throw Error(file.string() + ": cannot write (creating " + temporary.filename().string() +
                  ": " + std::strerror(errno) + ")");
  }
  throw Error(file.string() + ": cannot write (no free temporary name beside it)");
}

bool writeAll(int fd, const std::string& bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<size_t>(n);
  }
  return true;
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& file, const std::string& bytes) {
  std::filesystem::path temporary;
  const int fd = createTemporary(file, temporary);
  const bool written = writeAll(fd, bytes);
  const int writeErrno = errno;
  const bool closed = ::close(fd) == 0;
  std::error_code ec;
  if (!written || !closed) {
    std::filesystem::remove(temporary, ec);
    throw Error(file.string() + ": cannot write (" + temporary.filename().string() + ": " +
                std::strerror(written ? errno : writeErrno) + ")");
  }
  std::filesystem::rename(temporary, file, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    throw Error(file.string() + ": cannot write (" + ec.message() + ")");
  }
}

}  // namespace tvm
