#pragma once
// A reader that runs out of memory reports it as the project's Error naming the file, like
// any other bad input: the CLI then prints it and exits 1, and the GUI shows it while the
// session it already has stays open. (std::bad_alloc escaping to main was an abort: issue 17.)
// The readers check every count against the bytes that follow before sizing anything, so
// this is the backstop for a file that is simply larger than the machine can hold.
#include <filesystem>
#include <new>
#include <utility>

namespace tvm {

[[noreturn]] void throwOutOfMemory(const std::filesystem::path& file);

// `read()`, with std::bad_alloc turned into Error naming `file`.
template <typename Read>
auto guardMemory(const std::filesystem::path& file, Read&& read) -> decltype(read()) {
  try {
    return std::forward<Read>(read)();
  } catch (const std::bad_alloc&) {
    throwOutOfMemory(file);
  }
}

}  // namespace tvm
