#include "app/cli/stale_temporaries_report.h"

#include <cstdio>
#include <iostream>

#include "pipeline/formats/hidden_temporaries.h"

namespace tvm::cli {

void removeStaleTemporariesBeside(const std::filesystem::path& target) {
  const std::filesystem::path absolute = std::filesystem::absolute(target).lexically_normal();
  const std::filesystem::path clean = absolute.has_filename() ? absolute : absolute.parent_path();
  for (const RemovedTemporary& removed : removeStaleTemporaries(clean.parent_path())) {
    char size[32];
    std::snprintf(size, sizeof size, "%.1f MB", static_cast<double>(removed.bytes) / 1e6);
    std::cerr << "tvm: removed " << removed.path.string() << " (" << size
              << "), left by an interrupted save\n";
  }
}

}  // namespace tvm::cli
