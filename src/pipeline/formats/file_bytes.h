#pragma once
// Whole-file I/O for the parsers: one read into memory is far faster than stream extraction,
// and one write of a prepared buffer keeps writers simple.
#include <filesystem>
#include <string>
#include <string_view>

namespace tvm {

// The file's bytes; throws Error naming the file when it cannot be opened or read.
std::string readFileBytes(const std::filesystem::path& file);

// The file's bytes read into `buffer`, which only grows, so that a thread parsing frame after
// frame reuses the same memory: on this project's VMs fresh pages (and unmapping them) cost
// more than parsing. Returns a view of the bytes in `buffer`.
std::string_view readFileInto(const std::filesystem::path& file, std::string& buffer);

// readFileInto with a buffer of the calling thread's own (large buffers are released after
// use). The view is valid until the thread's next call.
std::string_view readFileReused(const std::filesystem::path& file);

// Replaces the file with `bytes`; throws Error naming the file on failure.
void writeFileBytes(const std::filesystem::path& file, std::string_view bytes);

}  // namespace tvm
