#include "pipeline/formats/settings_xml.h"

#include <charconv>
#include <cmath>
#include <pugixml.hpp>
#include <string_view>

#include "pipeline/formats/file_bytes.h"
#include "pipeline/formats/text_scan.h"

namespace tvm {

namespace {

bool isFpsName(std::string_view name) {
  return name == "fps" || name == "FPS" || name == "framerate" || name == "frameRate";
}

// The first matching element in document order (depth-first), or an empty node.
pugi::xml_node findFps(pugi::xml_node node) {
  for (pugi::xml_node child = node.first_child(); child; child = child.next_sibling()) {
    if (child.type() != pugi::node_element) continue;
    if (isFpsName(child.name())) return child;
    if (pugi::xml_node found = findFps(child)) return found;
  }
  return {};
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (scan::isBlank(s.front()) || s.front() == '\n'))
    s.remove_prefix(1);
  while (!s.empty() && (scan::isBlank(s.back()) || s.back() == '\n'))
    s.remove_suffix(1);
  return s;
}

}  // namespace

SequenceSettings readSettingsXml(const std::filesystem::path& file) {
  SequenceSettings settings;
  const std::string fallback = " (using " + std::to_string(static_cast<int>(kDefaultFps)) + " fps)";
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) {
    settings.warning = file.string() + ": no settings file" + fallback;
    return settings;
  }
  pugi::xml_document doc;
  const pugi::xml_parse_result result = doc.load_file(file.c_str());
  if (!result) {
    settings.warning = file.string() + ": malformed XML at offset " +
                       std::to_string(result.offset) + ": " + result.description() + fallback;
    return settings;
  }
  const pugi::xml_node root = doc.document_element();
  const pugi::xml_node fps =
      root ? (isFpsName(root.name()) ? root : findFps(root)) : pugi::xml_node();
  if (!fps) {
    settings.warning = file.string() +
                       ": no fps element (expected <fps>, <FPS>, <framerate> or <frameRate>)" +
                       fallback;
    return settings;
  }
  const pugi::xml_attribute attribute = fps.attribute("value");
  const std::string_view text = trim(attribute ? attribute.value() : fps.child_value());
  double value = 0;
  const char* end = text.data() + text.size();
  const char* q = scan::parseDouble(text.data(), end, value);
  if (!q || q != end || !std::isfinite(value) || value <= 0) {
    settings.warning = file.string() + ": <" + fps.name() + "> is '" + std::string(text) +
                       "' (expected a positive number)" + fallback;
    return settings;
  }
  settings.fps = value;
  return settings;
}

void writeSettingsXml(const std::filesystem::path& file, double fps) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, fps);
  writeFileBytes(file, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<settings>\n  <fps>" +
                           std::string(buffer, r.ptr) + "</fps>\n</settings>\n");
}

}  // namespace tvm
