#include "pipeline/formats/tracker_transforms.h"

#include <cstdint>

#include "pipeline/formats/file_bytes.h"
#include "pipeline/formats/out_of_memory.h"
#include "pipeline/formats/text_scan.h"
#include "pipeline/formats/tracker_file_name.h"
#include "pipeline/model/error.h"

namespace tvm {

namespace {
using namespace scan;
bool isSeparator(char c) {
  return isBlank(c) || c == '\n' || c == ',' || c == ';';
}
}  // namespace

std::vector<RigidTransform> parseTrackerTransforms(std::string_view text,
                                                   const std::string& fileName,
                                                   std::optional<long long> expectedCount) {
  std::vector<float> values;
  values.reserve(text.size() / 8);
  const char* p = text.data();
  const char* const end = p + text.size();
  int64_t line = 1;
  const char* lineStart = p;
  for (;;) {
    while (p < end && isSeparator(*p)) {
      if (*p == '\n') {
        ++line;
        lineStart = p + 1;
      }
      ++p;
    }
    if (p == end) break;
    float v = 0;
    const char* q = parseFloat(p, end, v);
    const auto fail = [&](const std::string& what) {
      throw Error(fileName + ":" + std::to_string(line) + ": " + what + ": " +
                  quote({lineStart, static_cast<size_t>(lineEnd(lineStart, end) - lineStart)}));
    };
    if (!q || (q < end && !isSeparator(*q)))
      fail("malformed number '" + std::string(tokenAt(p, end)) +
           "' (expected 12 numbers per center)");
    if (!std::isfinite(v))
      fail("number " + std::to_string(values.size()) + " is not finite (expected a finite number)");
    values.push_back(v);
    p = q;
  }
  if (values.size() % 12 != 0)
    throw Error(
        fileName + ": " + std::to_string(values.size()) +
        " numbers, expected a multiple of 12 (rotation row-major then translation per center)");
  const long long count = static_cast<long long>(values.size() / 12);
  if (expectedCount && count != *expectedCount)
    throw Error(fileName + ": " + std::to_string(count) + " transforms, expected " +
                std::to_string(*expectedCount) + " (K in the file name)");
  std::vector<RigidTransform> transforms(static_cast<size_t>(count));
  for (size_t i = 0; i < transforms.size(); ++i) {
    const float* v = values.data() + 12 * i;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        transforms[i].rotation(r, c) = v[3 * r + c];
    transforms[i].translation = Eigen::Vector3f(v[9], v[10], v[11]);
  }
  return transforms;
}

std::vector<RigidTransform> readTrackerTransforms(const std::filesystem::path& file) {
  std::optional<long long> expected;
  if (const auto name = parseTrackerFileName(file.filename().string());
      name && name->kind == "transform")
    expected = name->centers;
  return guardMemory(file, [&] {
    const std::string_view bytes = readFileReused(file);
    return parseTrackerTransforms(bytes, file.string(), expected);
  });
}

std::string formatTrackerTransforms(const std::vector<RigidTransform>& transforms) {
  std::string out;
  out.reserve(transforms.size() * 12 * 14);
  for (const RigidTransform& t : transforms) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        appendFloat(out, t.rotation(r, c));
        out += ' ';
      }
    for (int c = 0; c < 3; ++c) {
      appendFloat(out, t.translation(c));
      out += c < 2 ? ' ' : '\n';
    }
  }
  return out;
}

void writeTrackerTransforms(const std::filesystem::path& file,
                            const std::vector<RigidTransform>& transforms) {
  writeFileBytes(file, formatTrackerTransforms(transforms));
}

}  // namespace tvm
