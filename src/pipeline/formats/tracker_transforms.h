#pragma once
// The reference tracker's per-frame rigid motions, `<prefix>transform_<K>_<index>.txt`:
// 12 numbers per center, the rotation row-major then the translation. Separators may be
// blanks, newlines, ';' or ','.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pipeline/model/geometry.h"

namespace tvm {

// Throws Error naming the file on a malformed or non-finite number (with its line), a count
// of numbers that is not a multiple of 12, or, when `expectedCount` is given, a number of
// transforms that differs from it (naming both counts).
std::vector<RigidTransform> parseTrackerTransforms(std::string_view text,
                                                   const std::string& fileName,
                                                   std::optional<long long> expectedCount = {});

// Reads the file; the expected count is K from the file name when it follows the tracker's
// naming, otherwise any count is accepted.
std::vector<RigidTransform> readTrackerTransforms(const std::filesystem::path& file);

// One line of 12 shortest round-trip numbers per center.
std::string formatTrackerTransforms(const std::vector<RigidTransform>& transforms);
void writeTrackerTransforms(const std::filesystem::path& file,
                            const std::vector<RigidTransform>& transforms);

}  // namespace tvm
