#pragma once
// The hidden temporaries writers put beside what they write — `.<name>.partial-<6 hex>`
// folders (a save's folder before its rename, sequence_writer.h) and `.<name>.tmp-<pid>-<n>`
// files (atomic_file.h) — and removing the ones whose writer is gone. A killed save leaves
// its partial folder behind (tens of MB), a killed write its temporary file, and nothing else
// would ever remove them; the loader skips dot files, so they are never read.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace tvm {

// `.<target>.partial-<suffix>` (suffix: 6 lowercase hex digits).
std::string partialFolderName(const std::string& target, const std::string& suffix);
// `.<file>.tmp-<suffix>` (suffix: the writer's pid, '-', a counter).
std::string temporaryFileName(const std::string& file, const std::string& suffix);
bool isPartialFolderName(std::string_view name);
// Also the older `.<file>.tmp-<pid>`.
bool isTemporaryFileName(std::string_view name);

struct RemovedTemporary {
  std::filesystem::path path;
  std::uintmax_t bytes = 0;  // of the files it held
};

// Removes, in `folder` itself (not below), every partial folder and temporary file that no
// writer holds a lock on (writer_lock.h), so whose writer is gone; one a live process is
// writing is left alone, and so is anything not named as above (never a symlink). Returns
// what it removed. Never throws: an entry it cannot inspect or remove is left for next time.
std::vector<RemovedTemporary> removeStaleTemporaries(const std::filesystem::path& folder);

}  // namespace tvm
