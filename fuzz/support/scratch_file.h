#pragma once
// For readers that take a path (settings.xml, edit logs, tracking.json, presets, …): the
// input written to a file in a folder of this process's own (in /dev/shm when there is one,
// so no disk is touched), removed at exit. Path-based readers are fuzzed through their real
// entry point, file handling included.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace tvm::fuzz {

// The process's folder (created on first use).
const std::filesystem::path& scratchFolder();

// Writes the bytes to `scratchFolder() / name` (subfolders created) and returns its path.
std::filesystem::path writeScratch(const std::string& name, const uint8_t* data, size_t size);
std::filesystem::path writeScratch(const std::string& name, const std::string& bytes);

}  // namespace tvm::fuzz
