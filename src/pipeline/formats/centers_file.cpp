#include "pipeline/formats/centers_file.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <vector>

#include "pipeline/formats/file_bytes.h"
#include "pipeline/formats/out_of_memory.h"
#include "pipeline/formats/text_scan.h"
#include "pipeline/model/error.h"

namespace tvm {

namespace {

using namespace scan;

template <typename T>
T loadLittle(const char* p) {
  unsigned char raw[sizeof(T)];
  std::memcpy(raw, p, sizeof(T));
  if constexpr (std::endian::native == std::endian::big) std::reverse(raw, raw + sizeof(T));
  T value;
  std::memcpy(&value, raw, sizeof(T));
  return value;
}

template <typename T>
void appendLittle(std::string& out, T value) {
  unsigned char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  if constexpr (std::endian::native == std::endian::big) std::reverse(raw, raw + sizeof(T));
  out.append(reinterpret_cast<const char*>(raw), sizeof(T));
}

// Centers files separate values by blanks; ',' and ';' are tolerated as well.
bool isSeparator(char c) {
  return isBlank(c) || c == ',' || c == ';';
}

[[noreturn]] void unknown(const std::filesystem::path& file) {
  throw Error(file.string() + ": unknown centers format '" + file.extension().string() +
              "' (expected .bin or .xyz)");
}

}  // namespace

CentersFormat centersFormatOf(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".bin") return CentersFormat::Bin;
  if (ext == ".xyz") return CentersFormat::Xyz;
  return CentersFormat::None;
}

Points parseCentersBin(std::string_view bytes, const std::string& fileName) {
  if (bytes.size() < 4)
    throw Error(fileName + ": truncated: " + std::to_string(bytes.size()) +
                " bytes, expected at least 4 (an int32 center count)");
  const int32_t count = loadLittle<int32_t>(bytes.data());
  if (count < 0)
    throw Error(fileName + ": negative center count " + std::to_string(count) + " in the header");
  const uint64_t expected = 4 + uint64_t{12} * static_cast<uint64_t>(count);
  if (bytes.size() != expected)
    throw Error(fileName + ": the header says " + std::to_string(count) + " centers, expected " +
                std::to_string(expected) + " bytes (4 + " + std::to_string(count) +
                " × 12), found " + std::to_string(bytes.size()) +
                (bytes.size() < expected ? " (truncated)" : " (oversized)"));
  Points centers(count, 3);
  if constexpr (std::endian::native == std::endian::little) {
    if (count > 0) std::memcpy(centers.data(), bytes.data() + 4, size_t{12} * count);
  } else {
    for (int32_t i = 0; i < count; ++i)
      for (int c = 0; c < 3; ++c)
        centers(i, c) = loadLittle<float>(bytes.data() + 4 + 12 * i + 4 * c);
  }
  for (int32_t i = 0; i < count; ++i)
    if (!centers.row(i).allFinite())
      throw Error(fileName + ": center " + std::to_string(i) +
                  " is not finite (expected finite coordinates)");
  return centers;
}

Points parseCentersXyz(std::string_view text, const std::string& fileName) {
  std::vector<float> values;
  values.reserve(text.size() / 10);
  const char* p = text.data();
  const char* const end = p + text.size();
  int64_t line = 0;
  while (p < end) {
    ++line;
    const char* eol = lineEnd(p, end);
    const char* lineStart = p;
    p = pastBreak(eol, end);
    const auto fail = [&](const std::string& what) {
      throw Error(fileName + ":" + std::to_string(line) + ": " + what + ": " +
                  quote({lineStart, static_cast<size_t>(eol - lineStart)}));
    };
    const char* s = lineStart;
    while (s < eol && isSeparator(*s))
      ++s;
    if (s == eol || *s == '#') continue;  // blank lines and comments carry no center
    float xyz[3];
    int count = 0;
    while (s < eol && *s != '#') {
      float v = 0;
      const char* q = parseFloat(s, eol, v);
      if (!q || (q < eol && !isSeparator(*q) && *q != '#'))
        fail("malformed number '" + std::string(tokenAt(s, eol)) + "' (expected x y z)");
      if (count < 3) xyz[count] = v;
      ++count;
      s = q;
      while (s < eol && isSeparator(*s))
        ++s;
    }
    if (count != 3)
      fail("wrong field count: " + std::to_string(count) + " numbers (expected x y z)");
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(xyz[c]))
        fail("center " + std::to_string(values.size() / 3) +
             " is not finite (expected finite x y z)");
    values.insert(values.end(), xyz, xyz + 3);
  }
  return Eigen::Map<const Points>(values.data(), static_cast<Eigen::Index>(values.size() / 3), 3);
}

Points readCenters(const std::filesystem::path& file) {
  const CentersFormat format = centersFormatOf(file);
  if (format == CentersFormat::None) unknown(file);
  return guardMemory(file, [&] {
    const std::string_view bytes = readFileReused(file);
    return format == CentersFormat::Bin ? parseCentersBin(bytes, file.string())
                                        : parseCentersXyz(bytes, file.string());
  });
}

std::string formatCentersBin(const Points& centers) {
  std::string out;
  out.reserve(4 + 12 * static_cast<size_t>(centers.rows()));
  appendLittle<int32_t>(out, static_cast<int32_t>(centers.rows()));
  for (Eigen::Index i = 0; i < centers.rows(); ++i)
    for (int c = 0; c < 3; ++c)
      appendLittle<float>(out, centers(i, c));
  return out;
}

std::string formatCentersXyz(const Points& centers) {
  std::string out;
  out.reserve(40 * static_cast<size_t>(centers.rows()));
  for (Eigen::Index i = 0; i < centers.rows(); ++i) {
    for (int c = 0; c < 3; ++c) {
      if (c) out += ' ';
      appendFloat(out, centers(i, c));
    }
    out += '\n';
  }
  return out;
}

void writeCenters(const std::filesystem::path& file, const Points& centers) {
  switch (centersFormatOf(file)) {
    case CentersFormat::Bin:
      return writeFileBytes(file, formatCentersBin(centers));
    case CentersFormat::Xyz:
      return writeFileBytes(file, formatCentersXyz(centers));
    case CentersFormat::None:
      break;
  }
  unknown(file);
}

}  // namespace tvm
