#pragma once
// A file replaced all at once: written to a hidden temporary beside it, then renamed over it,
// so a reader (or a run interrupted mid-write, even by SIGKILL) sees either the old content or
// the new. The temporary (hidden_temporaries.h) is created exclusively (O_EXCL, the user's
// umask) and locked while it is written (writer_lock.h), so one a killed writer left behind
// is recognisably stale and removeStaleTemporaries removes it.
#include <filesystem>
#include <string>

namespace tvm {

// Throws Error naming the file when it cannot be written (the temporary is removed).
void writeFileAtomically(const std::filesystem::path& file, const std::string& bytes);

}  // namespace tvm
