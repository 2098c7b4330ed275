#include "pipeline/formats/tracker_file_name.h"

#include <charconv>

namespace tvm {

namespace {
bool allDigits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}
}  // namespace

std::optional<TrackerFileName> parseTrackerFileName(std::string_view name) {
  TrackerFileName out;
  const size_t dot = name.rfind('.');
  if (dot == std::string_view::npos) return std::nullopt;
  out.extension = std::string(name.substr(dot));
  const std::string_view stem = name.substr(0, dot);
  const size_t lastUnderscore = stem.rfind('_');
  if (lastUnderscore == std::string_view::npos || lastUnderscore == 0) return std::nullopt;
  const size_t kUnderscore = stem.rfind('_', lastUnderscore - 1);
  if (kUnderscore == std::string_view::npos) return std::nullopt;
  const std::string_view index = stem.substr(lastUnderscore + 1);
  const std::string_view k = stem.substr(kUnderscore + 1, lastUnderscore - kUnderscore - 1);
  if (!allDigits(index) || !allDigits(k)) return std::nullopt;
  const std::string_view head = stem.substr(0, kUnderscore);
  for (std::string_view kind : {"transform", "res"}) {
    if (head.size() >= kind.size() && head.substr(head.size() - kind.size()) == kind) {
      out.kind = std::string(kind);
      out.prefix = std::string(head.substr(0, head.size() - kind.size()));
      break;
    }
  }
  if (out.kind.empty()) return std::nullopt;
  if (std::from_chars(k.data(), k.data() + k.size(), out.centers).ec != std::errc())
    return std::nullopt;
  out.index = std::string(index);
  return out;
}

std::string formatTrackerFileName(const TrackerFileName& name) {
  return name.prefix + name.kind + "_" + std::to_string(name.centers) + "_" + name.index +
         name.extension;
}

}  // namespace tvm
