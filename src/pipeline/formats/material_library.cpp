#include "pipeline/formats/material_library.h"

#include <algorithm>
#include <system_error>

#include "pipeline/formats/file_bytes.h"
#include "pipeline/formats/text_scan.h"

namespace tvm {

namespace {

using namespace scan;

std::string_view trimmed(std::string_view text) {
  while (!text.empty() && isBlank(text.front()))
    text.remove_prefix(1);
  while (!text.empty() && isBlank(text.back()))
    text.remove_suffix(1);
  return text;
}

// The next blank-separated word of `rest`, taken off its front.
std::string_view nextWord(std::string_view& rest) {
  rest = trimmed(rest);
  size_t n = 0;
  while (n < rest.size() && !isBlank(rest[n]))
    ++n;
  const std::string_view word = rest.substr(0, n);
  rest.remove_prefix(n);
  return word;
}

bool isNumber(std::string_view word) {
  float value = 0;
  return !word.empty() &&
         parseFloat(word.data(), word.data() + word.size(), value) == word.data() + word.size();
}

// How many words follow a texture option: the spec's fixed ones, and up to 3 numbers for
// -o, -s and -t (u [v [w]]).
int optionWords(std::string_view option) {
  for (std::string_view one :
       {"-blendu", "-blendv", "-cc", "-clamp", "-bm", "-boost", "-texres", "-imfchan", "-type"})
    if (option == one) return 1;
  if (option == "-mm") return 2;
  if (option == "-o" || option == "-s" || option == "-t") return -3;
  return 0;
}

// The file name of a texture statement: what is left once its options are passed over.
std::string textureFile(std::string_view rest) {
  for (;;) {
    std::string_view probe = rest;
    const std::string_view word = nextWord(probe);
    if (word.size() < 2 || word.front() != '-' || isNumber(word)) break;
    rest = probe;
    const int words = optionWords(word);
    for (int i = 0; i < std::abs(words); ++i) {
      probe = rest;
      const std::string_view value = nextWord(probe);
      if (value.empty() || (words < 0 && !isNumber(value))) break;
      rest = probe;
    }
  }
  return std::string(trimmed(rest));
}

bool isTextureStatement(std::string_view keyword) {
  if (keyword.substr(0, 4) == "map_") return keyword.size() > 4;
  for (std::string_view one : {"bump", "disp", "decal", "refl", "norm"})
    if (keyword == one) return true;
  return false;
}

std::optional<Eigen::Vector3f> color(std::string_view rest) {
  Eigen::Vector3f c;
  for (int i = 0; i < 3; ++i) {
    const std::string_view word = nextWord(rest);
    if (!isNumber(word)) return std::nullopt;  // "Kd spectral file" and the like
    parseFloat(word.data(), word.data() + word.size(), c[i]);
  }
  return c;
}

}  // namespace

const std::string* Material::diffuseMap() const {
  for (const MaterialTexture& t : textures)
    if (t.statement == "map_Kd" && !t.file.empty()) return &t.file;
  return nullptr;
}

const Material* MaterialLibrary::find(std::string_view name) const {
  for (const Material& m : materials)
    if (m.name == name) return &m;
  return nullptr;
}

std::vector<std::string> MaterialLibrary::textureFiles() const {
  std::vector<std::string> files;
  for (const Material& m : materials)
    for (const MaterialTexture& t : m.textures)
      if (!t.file.empty() && std::find(files.begin(), files.end(), t.file) == files.end())
        files.push_back(t.file);
  return files;
}

MaterialLibrary parseMaterialLibrary(std::string_view text) {
  MaterialLibrary library;
  const char* p = text.data();
  const char* const end = p + text.size();
  while (p < end) {
    const char* eol = lineEnd(p, end);
    std::string_view rest(p, static_cast<size_t>(eol - p));
    p = pastBreak(eol, end);
    const std::string_view keyword = nextWord(rest);
    if (keyword.empty() || keyword.front() == '#') continue;
    if (keyword == "newmtl") {
      library.materials.push_back({std::string(trimmed(rest)), std::nullopt, {}});
      continue;
    }
    if (library.materials.empty()) continue;  // statements before any material mean nothing
    Material& material = library.materials.back();
    if (keyword == "Kd") {
      material.diffuse = color(rest);
    } else if (isTextureStatement(keyword)) {
      material.textures.push_back({std::string(keyword), textureFile(rest)});
    }
  }
  return library;
}

MaterialLibrary readMaterialLibrary(const std::filesystem::path& file) {
  return parseMaterialLibrary(readFileBytes(file));
}

std::filesystem::path resolveMaterialPath(const std::filesystem::path& folder,
                                          const std::string& name) {
  const std::filesystem::path written = folder / name;
  if (name.find('\\') == std::string::npos) return written;
  std::error_code ec;
  if (std::filesystem::exists(written, ec)) return written;
  std::string slashed = name;
  std::replace(slashed.begin(), slashed.end(), '\\', '/');
  return folder / slashed;
}

}  // namespace tvm
