#include "support/test_paths.h"

#include <unistd.h>
#include <atomic>
#include <fstream>
#include <random>
#include <sstream>

namespace tvm::test {

std::filesystem::path sharedData() {
  const std::filesystem::path path = TVM_SHARED_DATA;
  std::error_code ec;
  return std::filesystem::is_directory(path, ec) ? std::filesystem::canonical(path)
                                                 : std::filesystem::path();
}

ScratchDir::ScratchDir() {
  static std::atomic<int> counter{0};
  std::random_device device;
  path_ = std::filesystem::temp_directory_path() /
          ("tvm-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + "-" +
           std::to_string(device()));
  std::filesystem::create_directories(path_);
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::string fileBytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

}  // namespace tvm::test
