#pragma once
// Where tests find real data and make scratch folders.
#include <filesystem>
#include <string>

namespace tvm::test {

// ../shared/data beside the checkout, or empty when it is absent (users' machines).
std::filesystem::path sharedData();
// `sharedData() / name`, or skips the calling test with a message when it is absent.
#define TVM_REQUIRE_SHARED(var, name)                                     \
  const std::filesystem::path var = ::tvm::test::sharedData() / (name);   \
  if (::tvm::test::sharedData().empty() || !std::filesystem::exists(var)) \
  GTEST_SKIP() << "shared data '" << (name) << "' not found beside the checkout"

// The file's bytes, as they are on disk (empty when it cannot be read).
std::string fileBytes(const std::filesystem::path& file);

// A fresh, empty folder for one test, removed when the ScratchDir goes away.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

}  // namespace tvm::test
