#pragma once
// A file replaced all at once: written to a hidden temporary beside it, then renamed over it,
// so a reader (or a run interrupted mid-write) sees either the old content or the new.
#include <filesystem>
#include <string>

namespace tvm {

// Throws Error naming the file when it cannot be written (the temporary is removed).
void writeFileAtomically(const std::filesystem::path& file, const std::string& bytes);

}  // namespace tvm
