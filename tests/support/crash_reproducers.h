#pragma once
// Inputs that once crashed a reader (an abort, a terabyte allocation, undefined behaviour),
// each a tiny sequence folder. The pipeline, CLI and GUI tests all open every one and expect
// an error naming the file and what was expected: one list, so a new finding (from the fuzz
// targets in fuzz/) is added once and checked at every boundary.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace tvm::test {

struct CrashReproducer {
  std::string name;  // what it once did, for test output
  // Files relative to the sequence folder, with their bytes.
  std::vector<std::pair<std::string, std::string>> files;
  std::string badFile;   // the file the error must name
  std::string expected;  // text the error must contain
};

const std::vector<CrashReproducer>& crashReproducers();

// Writes the reproducer's files into `folder` (created).
void writeReproducer(const CrashReproducer& reproducer, const std::filesystem::path& folder);

}  // namespace tvm::test
