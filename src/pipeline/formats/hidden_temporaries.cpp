#include "pipeline/formats/hidden_temporaries.h"

#include <algorithm>
#include <optional>
#include <system_error>

#include "pipeline/formats/writer_lock.h"

namespace tvm {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kPartial = ".partial-";
constexpr std::string_view kTemporary = ".tmp-";

bool allOf(std::string_view text, bool (*accept)(char)) {
  return !text.empty() && std::all_of(text.begin(), text.end(), accept);
}
bool isDigit(char c) {
  return c >= '0' && c <= '9';
}
bool isHex(char c) {
  return isDigit(c) || (c >= 'a' && c <= 'f');
}

// `.<non-empty name><marker><suffix>`, the suffix what follows the last marker.
std::optional<std::string_view> suffixAfter(std::string_view name, std::string_view marker) {
  if (name.size() < 2 || name[0] != '.') return std::nullopt;
  const size_t at = name.rfind(marker);
  if (at == std::string_view::npos || at < 2) return std::nullopt;
  return name.substr(at + marker.size());
}

std::uintmax_t bytesIn(const fs::path& path, bool folder) {
  std::error_code ec;
  if (!folder) {
    const std::uintmax_t size = fs::file_size(path, ec);
    return ec ? 0 : size;
  }
  std::uintmax_t total = 0;
  for (fs::recursive_directory_iterator i(path, ec), end; !ec && i != end; i.increment(ec)) {
    std::error_code sizeError;
    if (i->is_regular_file(sizeError)) {
      const std::uintmax_t size = i->file_size(sizeError);
      if (!sizeError) total += size;
    }
  }
  return total;
}

}  // namespace

std::string partialFolderName(const std::string& target, const std::string& suffix) {
  // Built by appending: GCC 12 warns falsely (-Wrestrict) on "." + std::string.
  std::string name(1, '.');
  name.append(target).append(kPartial).append(suffix);
  return name;
}

std::string temporaryFileName(const std::string& file, const std::string& suffix) {
  std::string name(1, '.');
  name.append(file).append(kTemporary).append(suffix);
  return name;
}

bool isPartialFolderName(std::string_view name) {
  const auto suffix = suffixAfter(name, kPartial);
  return suffix && suffix->size() == 6 && allOf(*suffix, isHex);
}

bool isTemporaryFileName(std::string_view name) {
  const auto suffix = suffixAfter(name, kTemporary);
  if (!suffix) return false;
  const size_t dash = suffix->find('-');
  if (dash == std::string_view::npos) return allOf(*suffix, isDigit);
  return allOf(suffix->substr(0, dash), isDigit) && allOf(suffix->substr(dash + 1), isDigit);
}

std::vector<RemovedTemporary> removeStaleTemporaries(const fs::path& folder) {
  std::vector<RemovedTemporary> removed;
  std::error_code ec;
  for (fs::directory_iterator i(folder, ec), end; !ec && i != end; i.increment(ec)) {
    const fs::path path = i->path();
    const std::string name = path.filename().string();
    std::error_code statusError;
    const fs::file_status status = i->symlink_status(statusError);
    if (statusError) continue;
    const bool folderCandidate = fs::is_directory(status) && isPartialFolderName(name);
    const bool fileCandidate = fs::is_regular_file(status) && isTemporaryFileName(name);
    if (!folderCandidate && !fileCandidate) continue;
    try {
      // Held while removing, so a writer that locks it after us finds its path gone
      // (WriterLock::tryAcquire then says so) instead of writing into a removed folder.
      const std::optional<WriterLock> lock = WriterLock::tryAcquire(path);
      if (!lock) continue;  // a live writer's (or already gone)
      const std::uintmax_t bytes = bytesIn(path, folderCandidate);
      std::error_code removeError;
      if (folderCandidate)
        fs::remove_all(path, removeError);
      else
        fs::remove(path, removeError);
      if (!removeError) removed.push_back({path, bytes});
    } catch (const std::exception&) {
      continue;  // cannot be opened (permissions): not ours to judge
    }
  }
  return removed;
}

}  // namespace tvm
