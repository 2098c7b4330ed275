#include "pipeline/formats/out_of_memory.h"

#include <string>
#include <system_error>

#include "pipeline/model/error.h"

namespace tvm {

void throwOutOfMemory(const std::filesystem::path& file) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  throw Error(file.string() + ": out of memory while reading it (" +
              (ec ? std::string("size unknown") : std::to_string(size) + " bytes on disk") +
              "; expected a file this machine can hold)");
}

}  // namespace tvm
