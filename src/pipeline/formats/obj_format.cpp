#include "pipeline/formats/obj_format.h"

#include <cstdint>
#include <vector>

#include "pipeline/formats/file_bytes.h"
#include "pipeline/formats/text_scan.h"
#include "pipeline/model/error.h"

namespace tvm {

namespace {

using namespace scan;

struct ObjParser {
  ObjParser(const std::string& name, std::vector<float>& coordBuffer,
            std::vector<int32_t>& indexBuffer)
      : fileName(name), coords(coordBuffer), indices(indexBuffer) {
    coords.clear();
    indices.clear();
  }

  const std::string& fileName;
  const char* lineStart = nullptr;
  const char* lineStop = nullptr;
  int64_t lineNumber = 0;

  std::vector<float>& coords;     // x y z per vertex
  std::vector<int32_t>& indices;  // 3 per triangle, 0-based

  // The largest positive index and where it was, checked once the vertex count is final
  // (a face may name a vertex defined further down).
  int64_t maxPositive = 0;
  int64_t maxPositiveLine = 0;
  std::string_view maxPositiveText;

  [[noreturn]] void fail(const std::string& what) const {
    throw Error(fileName + ":" + std::to_string(lineNumber) + ": " + what + ": " +
                quote({lineStart, static_cast<size_t>(lineStop - lineStart)}));
  }

  static bool endsField(const char* p, const char* end) {
    return p == end || isBlank(*p) || *p == '#';
  }

  void vertex(const char* p, const char* end) {
    float values[7];
    int count = 0;
    for (;;) {
      p = skipBlanks(p, end);
      if (p == end || *p == '#') break;
      float value = 0;
      const char* q = parseFloat(p, end, value);
      if (!q || !endsField(q, end))
        fail("malformed number '" + std::string(tokenAt(p, end)) + "' (expected a decimal number)");
      if (count < 7) values[count] = value;
      ++count;
      p = q;
    }
    if (count < 3 || count > 7)
      fail("wrong field count: " + std::to_string(count) +
           " numbers after 'v' (expected x y z, optionally w or r g b)");
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(values[i]))
        fail(std::string("coordinate ") + "xyz"[i] + " is not finite (expected a finite number)");
    coords.insert(coords.end(), values, values + 3);
  }

  // One face corner "i", "i/t", "i//n" or "i/t/n"; returns the 0-based vertex index.
  const char* corner(const char* p, const char* end, int64_t vertexCount, int32_t& index) {
    int64_t value = 0;
    const char* q = parseInt(p, end, value);
    if (!q)
      fail("malformed face index '" + std::string(tokenAt(p, end)) + "' (expected an integer)");
    const char* const digitsEnd = q;
    // Texture and normal references are not used, but they must still be integers.
    for (int part = 0; part < 2 && q < end && *q == '/'; ++part) {
      ++q;
      if (q < end && (isDigit(*q) || *q == '-' || *q == '+')) {
        int64_t ignored = 0;
        q = parseInt(q, end, ignored);
        if (!q)
          fail("malformed face index '" + std::string(tokenAt(p, end)) +
               "' (expected i, i/t, i//n or i/t/n)");
      }
    }
    if (!endsField(q, end))
      fail("malformed face index '" + std::string(tokenAt(p, end)) +
           "' (expected i, i/t, i//n or i/t/n)");
    if (value == 0) fail("face index 0 (OBJ indices start at 1, or -1 for the last vertex)");
    // As written: parseInt clamps beyond ±2^62, and a message must show the file's number.
    const std::string_view text(p, static_cast<size_t>(digitsEnd - p));
    if (value < 0) {
      if (-value > vertexCount)
        fail("face index " + std::string(text) + " out of range (expected -1..-" +
             std::to_string(vertexCount) + ": " + std::to_string(vertexCount) +
             " vertices so far)");
      index = static_cast<int32_t>(vertexCount + value);
    } else {
      if (value > INT32_MAX)
        fail("face index " + std::string(text) + " out of range (expected at most " +
             std::to_string(INT32_MAX) + ")");
      if (value > maxPositive) {
        maxPositive = value;
        maxPositiveLine = lineNumber;
        maxPositiveText = {lineStart, static_cast<size_t>(lineStop - lineStart)};
      }
      index = static_cast<int32_t>(value - 1);
    }
    return q;
  }

  void face(const char* p, const char* end) {
    const int64_t vertexCount = static_cast<int64_t>(coords.size() / 3);
    int32_t first = 0;
    int32_t previous = 0;
    int count = 0;
    for (;;) {
      p = skipBlanks(p, end);
      if (p == end || *p == '#') break;
      int32_t index = 0;
      p = corner(p, end, vertexCount, index);
      if (count == 0) {
        first = index;
      } else if (count >= 2) {
        indices.push_back(first);
        indices.push_back(previous);
        indices.push_back(index);
      }
      previous = index;
      ++count;
    }
    if (count < 3)
      fail("wrong field count: " + std::to_string(count) +
           " corners after 'f' (expected at least 3)");
  }

  Mesh parse(std::string_view text) {
    // Rough guesses from typical line lengths: avoids most regrowth without overcommitting.
    coords.reserve(text.size() / 24);
    indices.reserve(text.size() / 12);
    const char* p = text.data();
    const char* const end = p + text.size();
    while (p < end) {
      ++lineNumber;
      const char* eol = lineEnd(p, end);
      lineStart = p;
      lineStop = eol;
      const char* s = skipBlanks(p, eol);
      if (s < eol) {
        const bool bare = s + 1 == eol || isBlank(s[1]) || s[1] == '#';
        if (s[0] == 'v' && bare) {
          vertex(s + 1, eol);
        } else if (s[0] == 'f' && bare) {
          face(s + 1, eol);
        }
        // Everything else (comments, vn, vt, o, g, s, usemtl, mtllib, l, ...) is ignored.
      }
      p = pastBreak(eol, end);
    }
    const int64_t vertexCount = static_cast<int64_t>(coords.size() / 3);
    if (maxPositive > vertexCount) {
      lineNumber = maxPositiveLine;
      lineStart = maxPositiveText.data();
      lineStop = lineStart + maxPositiveText.size();
      fail("face index " + std::to_string(maxPositive) + " out of range (expected 1.." +
           std::to_string(vertexCount) + ": the file has " + std::to_string(vertexCount) +
           " vertices)");
    }
    if (vertexCount == 0) throw Error(fileName + ": empty mesh: no vertices (expected 'v' lines)");
    if (indices.empty())
      throw Error(fileName + ": empty mesh: no faces (expected 'f' lines with 3 or more corners)");
    Mesh mesh;
    mesh.vertices = Eigen::Map<const Points>(coords.data(), vertexCount, 3);
    mesh.triangles = Eigen::Map<const Triangles>(indices.data(),
                                                 static_cast<Eigen::Index>(indices.size() / 3), 3);
    return mesh;
  }
};

}  // namespace

Mesh parseObj(std::string_view text, const std::string& fileName) {
  // Scratch arrays kept per thread: a loader parsing frame after frame then touches no fresh
  // memory except the mesh it returns (fresh pages are slow on virtual machines).
  thread_local std::vector<float> coords;
  thread_local std::vector<int32_t> indices;
  constexpr size_t keepAtMost = size_t{16} << 20;
  if (coords.capacity() > keepAtMost) std::vector<float>().swap(coords);
  if (indices.capacity() > keepAtMost) std::vector<int32_t>().swap(indices);
  ObjParser parser(fileName, coords, indices);
  return parser.parse(text);
}

Mesh readObj(const std::filesystem::path& file) {
  const std::string_view bytes = readFileReused(file);
  return parseObj(bytes, file.string());
}

std::string formatObj(const Mesh& mesh) {
  std::string text;
  text.reserve(static_cast<size_t>(mesh.vertices.rows()) * 40 +
               static_cast<size_t>(mesh.triangles.rows()) * 24);
  for (Eigen::Index i = 0; i < mesh.vertices.rows(); ++i) {
    text += 'v';
    for (int c = 0; c < 3; ++c) {
      text += ' ';
      scan::appendFloat(text, mesh.vertices(i, c));
    }
    text += '\n';
  }
  for (Eigen::Index i = 0; i < mesh.triangles.rows(); ++i) {
    text += 'f';
    for (int c = 0; c < 3; ++c) {
      text += ' ';
      scan::appendInt(text, int64_t{mesh.triangles(i, c)} + 1);
    }
    text += '\n';
  }
  return text;
}

void writeObj(const std::filesystem::path& file, const Mesh& mesh) {
  writeFileBytes(file, formatObj(mesh));
}

}  // namespace tvm
