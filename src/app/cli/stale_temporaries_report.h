#pragma once
// Before a command saves a new folder: removes the partial folders (and temporary files)
// that killed saves left beside it and says so on stderr, so the space they took (tens of MB
// each) does not vanish unexplained. Only those no live process holds (hidden_temporaries.h).
#include <filesystem>

namespace tvm::cli {

void removeStaleTemporariesBeside(const std::filesystem::path& target);

}  // namespace tvm::cli
