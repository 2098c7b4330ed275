#pragma once
// The reference tracker names its per-frame outputs `<prefix><kind>_<K>_<index>.<ext>`:
// centers "mesh_000res_1000_007.bin" (kind "res") and rigid motions
// "mesh_000transform_1000_007.txt" (kind "transform"), K being the number of centers.
#include <optional>
#include <string>
#include <string_view>

namespace tvm {

struct TrackerFileName {
  std::string prefix;     // "mesh_000"
  std::string kind;       // "res" or "transform"
  long long centers = 0;  // K
  std::string index;      // "007", spelled as in the name
  std::string extension;  // ".bin"
};

// Parses a file name (not a path) of the form above with kind "res" or "transform".
std::optional<TrackerFileName> parseTrackerFileName(std::string_view name);

std::string formatTrackerFileName(const TrackerFileName& name);

}  // namespace tvm
