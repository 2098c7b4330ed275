#include "pipeline/formats/file_bytes.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "pipeline/model/error.h"

namespace tvm {

namespace {
struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

std::string reason() {
  return std::strerror(errno);
}

// A file larger than the machine's memory cannot be read into it: say so before trying
// (the allocation might succeed under overcommit and the process be killed later).
void checkFitsInMemory(const std::filesystem::path& file, uintmax_t size) {
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long pageSize = ::sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || pageSize <= 0) return;  // unknown: the allocation decides
  const uintmax_t memory = static_cast<uintmax_t>(pages) * static_cast<uintmax_t>(pageSize);
  if (size >= memory)
    throw Error(file.string() + ": " + std::to_string(size) + " bytes, more than this machine's " +
                std::to_string(memory) + " bytes of memory (expected a file it can hold)");
}
}  // namespace

std::string readFileBytes(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw Error(file.string() + ": is a folder (expected a file)");
  FilePtr f(std::fopen(file.c_str(), "rb"));
  if (!f) throw Error(file.string() + ": cannot open for reading (" + reason() + ")");
  std::string bytes;
  const auto size = std::filesystem::file_size(file, ec);
  if (!ec) checkFitsInMemory(file, size);
  if (!ec) bytes.resize(size);
  size_t got = bytes.empty() ? 0 : std::fread(bytes.data(), 1, bytes.size(), f.get());
  if (got != bytes.size()) throw Error(file.string() + ": read error (" + reason() + ")");
  // The size may have changed since it was asked (or be unknown, e.g. a pipe): read the rest.
  char chunk[65536];
  while ((got = std::fread(chunk, 1, sizeof chunk, f.get())) > 0)
    bytes.append(chunk, got);
  if (std::ferror(f.get())) throw Error(file.string() + ": read error (" + reason() + ")");
  return bytes;
}

std::string_view readFileInto(const std::filesystem::path& file, std::string& buffer) {
  FilePtr f(std::fopen(file.c_str(), "rb"));
  if (!f) {
    const std::string why = reason();
    std::error_code ec;
    if (std::filesystem::is_directory(file, ec))
      throw Error(file.string() + ": is a folder (expected a file)");
    throw Error(file.string() + ": cannot open for reading (" + why + ")");
  }
  std::error_code ec;
  const auto expected = std::filesystem::file_size(file, ec);
  if (!ec) checkFitsInMemory(file, expected);
  // One spare byte, so that reaching the end is seen by a short read, not another call.
  const size_t want = ec ? size_t{65536} : static_cast<size_t>(expected) + 1;
  if (buffer.size() < want) buffer.resize(want);
  size_t size = 0;
  for (;;) {
    size += std::fread(buffer.data() + size, 1, buffer.size() - size, f.get());
    if (size < buffer.size()) break;
    buffer.resize(buffer.size() * 2);  // the file grew, or its size was unknown
  }
  if (std::ferror(f.get())) throw Error(file.string() + ": read error (" + reason() + ")");
  return {buffer.data(), size};
}

std::string_view readFileReused(const std::filesystem::path& file) {
  thread_local std::string buffer;
  constexpr size_t keepAtMost = size_t{64} << 20;
  if (buffer.capacity() > keepAtMost) std::string().swap(buffer);
  return readFileInto(file, buffer);
}

void writeFileBytes(const std::filesystem::path& file, std::string_view bytes) {
  FilePtr f(std::fopen(file.c_str(), "wb"));
  if (!f) throw Error(file.string() + ": cannot open for writing (" + reason() + ")");
  if (!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), f.get()) != bytes.size())
    throw Error(file.string() + ": write error (" + reason() + ")");
  if (std::fclose(f.release()) != 0)
    throw Error(file.string() + ": write error on close (" + reason() + ")");
}

}  // namespace tvm
