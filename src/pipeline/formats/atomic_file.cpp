#include "pipeline/formats/atomic_file.h"

#include <unistd.h>

#include <fstream>

#include "pipeline/model/error.h"

namespace tvm {

void writeFileAtomically(const std::filesystem::path& file, const std::string& bytes) {
  // Hidden (the loader skips dot files) and named by process, so two writers never share it.
  std::string name(1, '.');
  name.append(file.filename().string()).append(".tmp-").append(std::to_string(::getpid()));
  const std::filesystem::path temporary = file.parent_path() / name;
  std::error_code ec;
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) {
      std::filesystem::remove(temporary, ec);
      throw Error(file.string() + ": cannot write (" + temporary.filename().string() + " failed)");
    }
  }
  std::filesystem::rename(temporary, file, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    throw Error(file.string() + ": cannot write (" + ec.message() + ")");
  }
}

}  // namespace tvm
