#pragma once
// Whole-file I/O for the parsers: one read into memory is far faster than stream extraction,
// and one write of a prepared buffer keeps writers simple.
#include <filesystem>
#include <string>
#include <string_view>

namespace tvm {

// The file's bytes; throws Error naming the file when it cannot be opened or read.
std::string readFileBytes(const std::filesystem::path& file);

// Replaces the file with `bytes`; throws Error naming the file on failure.
void writeFileBytes(const std::filesystem::path& file, std::string_view bytes);

}  // namespace tvm
