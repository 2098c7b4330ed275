#pragma once
// Tracked centers of one frame: `.bin` (int32 count, then count × 3 float32, little-endian)
// or `.xyz` (one "x y z" line per center; line i is center i in every frame).
#include <filesystem>
#include <string>
#include <string_view>

#include "pipeline/model/geometry.h"
#include "pipeline/model/sequence.h"

namespace tvm {

// Bin or Xyz from the extension (any letter case), None for anything else.
CentersFormat centersFormatOf(const std::filesystem::path& file);

// Throw Error naming the file: .bin when its size disagrees with its header (naming the
// count, the bytes expected and found) or a center is not finite (naming its index); .xyz on
// a malformed line (naming the line and its text) or a non-finite value.
Points parseCentersBin(std::string_view bytes, const std::string& fileName);
Points parseCentersXyz(std::string_view text, const std::string& fileName);
// Dispatches on the extension.
Points readCenters(const std::filesystem::path& file);

std::string formatCentersBin(const Points& centers);
// Shortest round-trip decimals: reading gives back the same bits.
std::string formatCentersXyz(const Points& centers);
// Dispatches on the extension.
void writeCenters(const std::filesystem::path& file, const Points& centers);

}  // namespace tvm
