#include "pipeline/formats/off_format.h"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "pipeline/formats/file_bytes.h"
#include "pipeline/formats/text_scan.h"
#include "pipeline/model/error.h"

namespace tvm {

namespace {

using namespace scan;

class OffParser {
 public:
  OffParser(std::string_view text, const std::string& fileName)
      : p_(text.data()), end_(text.data() + text.size()), fileName_(fileName) {}

  Mesh parse() {
    if (!nextLine()) fail("empty file (expected an OFF header or a counts line)");
    const char* s = skipBlanks(lineStart_, lineStop_);
    const std::string_view first = tokenAt(s, lineStop_);
    // "OFF", and the variants with colors/normals whose extra values are ignored.
    if (first.size() >= 3 && first.substr(first.size() - 3) == "OFF") {
      const std::string_view rest = tokenAt(skipBlanks(s + first.size(), lineStop_), lineStop_);
      if (rest == "BINARY") failLine("binary OFF is not supported (expected ascii OFF)");
      cursor_ = s + first.size();
      if (skipBlanks(cursor_, lineStop_) == lineStop_) {
        if (!nextLine())
          fail("no counts line after the OFF header (expected 'vertices faces edges')");
        cursor_ = lineStart_;
      }
    } else {
      cursor_ = lineStart_;
    }
    // Counts are checked against the bytes that follow before anything is sized from them:
    // a vertex line takes at least 6 bytes ("0 0 0\n"), a face line 8 ("3 0 1 2\n"; the
    // last line may lack its break). A larger count is a damaged counts line.
    const int64_t vertexCount = count("vertex", 6);
    const int64_t faceCount = count("face", 8);
    // The edge count is optional and unused.
    if (skipBlanks(cursor_, lineStop_) != lineStop_) {
      int64_t ignored = 0;
      integer(ignored, "edge count");
    }
    if (vertexCount > INT32_MAX)  // indices are int32
      failLine("vertex count " + std::to_string(vertexCount) + " is above " +
               std::to_string(INT32_MAX) + " (expected 'vertices faces edges')");
    Mesh mesh;
    mesh.vertices.resize(vertexCount, 3);
    for (int64_t i = 0; i < vertexCount; ++i) {
      if (!nextLine())
        fail("truncated: expected " + std::to_string(vertexCount) +
             " vertices, the file ends after " + std::to_string(i));
      cursor_ = lineStart_;
      for (int c = 0; c < 3; ++c) {
        const char* at = skipBlanks(cursor_, lineStop_);
        float v = 0;
        const char* q = at < lineStop_ ? parseFloat(at, lineStop_, v) : nullptr;
        if (at == lineStop_)
          failLine("wrong field count: vertex " + std::to_string(i) +
                   " has fewer than 3 coordinates (expected x y z)");
        if (!q || (q < lineStop_ && !isBlank(*q)))
          failLine("malformed number '" + std::string(tokenAt(at, lineStop_)) +
                   "' (expected a decimal number)");
        if (!std::isfinite(v))
          failLine(std::string("coordinate ") + "xyz"[c] + " of vertex " + std::to_string(i) +
                   " is not finite (expected a finite number)");
        mesh.vertices(i, c) = v;
        cursor_ = q;
      }
    }
    std::vector<int32_t> triangles;
    triangles.reserve(static_cast<size_t>(faceCount) * 3);
    std::vector<int32_t> corners;
    for (int64_t i = 0; i < faceCount; ++i) {
      if (!nextLine())
        fail("truncated: expected " + std::to_string(faceCount) + " faces, the file ends after " +
             std::to_string(i));
      cursor_ = lineStart_;
      int64_t n = 0;
      integer(n, "corner count");
      if (n < 3)
        failLine("face " + std::to_string(i) + " has " + std::to_string(n) +
                 " corners (expected at least 3)");
      corners.clear();
      for (int64_t k = 0; k < n; ++k) {
        int64_t index = 0;
        if (skipBlanks(cursor_, lineStop_) == lineStop_)
          failLine("wrong field count: face " + std::to_string(i) + " lists fewer than " +
                   std::to_string(n) + " vertex indices");
        const std::string_view text = integer(index, "vertex index");
        if (index < 0 || index >= vertexCount)
          failLine("vertex index " + std::string(text) + " out of range (expected 0.." +
                   std::to_string(vertexCount - 1) + ")");
        corners.push_back(static_cast<int32_t>(index));
      }
      for (size_t k = 2; k < corners.size(); ++k)
        triangles.insert(triangles.end(), {corners[0], corners[k - 1], corners[k]});
    }
    if (vertexCount == 0) fail("empty mesh: no vertices (expected a vertex count above 0)");
    if (triangles.empty()) fail("empty mesh: no faces (expected a face count above 0)");
    mesh.triangles = Eigen::Map<const Triangles>(
        triangles.data(), static_cast<Eigen::Index>(triangles.size() / 3), 3);
    return mesh;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw Error(fileName_ + ": " + what); }
  [[noreturn]] void failLine(const std::string& what) const {
    throw Error(fileName_ + ":" + std::to_string(line_) + ": " + what + ": " +
                quote({lineStart_, static_cast<size_t>(lineStop_ - lineStart_)}));
  }

  // Advances to the next line with content; its comment is cut off. False at the end.
  bool nextLine() {
    while (p_ < end_) {
      ++line_;
      const char* eol = lineEnd(p_, end_);
      lineStart_ = p_;
      lineStop_ = eol;
      p_ = pastBreak(eol, end_);
      if (const void* hash = std::memchr(lineStart_, '#', static_cast<size_t>(eol - lineStart_)))
        lineStop_ = static_cast<const char*>(hash);
      if (skipBlanks(lineStart_, lineStop_) != lineStop_) return true;
    }
    return false;
  }

  // Parses an integer at the cursor; returns its text (for messages: a clamped value would
  // not be the number the file holds).
  std::string_view integer(int64_t& out, const char* what) {
    const char* at = skipBlanks(cursor_, lineStop_);
    const char* q = parseInt(at, lineStop_, out);
    if (!q || (q < lineStop_ && !isBlank(*q)))
      failLine(std::string("malformed ") + what + " '" + std::string(tokenAt(at, lineStop_)) +
               "' (expected an integer)");
    cursor_ = q;
    return {at, static_cast<size_t>(q - at)};
  }

  // A count on the counts line, which `bytesEach` × count bytes must fit after.
  int64_t count(const char* what, int64_t bytesEach) {
    if (skipBlanks(cursor_, lineStop_) == lineStop_)
      failLine(std::string("wrong field count: no ") + what +
               " count (expected 'vertices faces edges')");
    int64_t n = 0;
    const std::string_view text = integer(n, (std::string(what) + " count").c_str());
    if (n < 0) failLine(std::string("negative ") + what + " count");
    const auto rest = static_cast<int64_t>(end_ - p_);
    if (n > rest / bytesEach + 1)
      failLine(std::string(what) + " count " + std::string(text) + " does not fit in the " +
               std::to_string(rest) + " bytes that follow (expected 'vertices faces edges')");
    return n;
  }

  const char* p_;
  const char* end_;
  const std::string& fileName_;
  const char* lineStart_ = nullptr;
  const char* lineStop_ = nullptr;
  const char* cursor_ = nullptr;
  int64_t line_ = 0;
};

}  // namespace

Mesh parseOff(std::string_view text, const std::string& fileName) {
  return OffParser(text, fileName).parse();
}

Mesh readOff(const std::filesystem::path& file) {
  const std::string_view bytes = readFileReused(file);
  return parseOff(bytes, file.string());
}

std::string formatOff(const Mesh& mesh) {
  std::string out = "OFF\n" + std::to_string(mesh.vertices.rows()) + " " +
                    std::to_string(mesh.triangles.rows()) + " 0\n";
  out.reserve(out.size() + static_cast<size_t>(mesh.vertices.rows()) * 40 +
              static_cast<size_t>(mesh.triangles.rows()) * 24);
  for (Eigen::Index i = 0; i < mesh.vertices.rows(); ++i) {
    for (int c = 0; c < 3; ++c) {
      if (c) out += ' ';
      appendFloat(out, mesh.vertices(i, c));
    }
    out += '\n';
  }
  for (Eigen::Index i = 0; i < mesh.triangles.rows(); ++i) {
    out += '3';
    for (int c = 0; c < 3; ++c) {
      out += ' ';
      appendInt(out, mesh.triangles(i, c));
    }
    out += '\n';
  }
  return out;
}

void writeOff(const std::filesystem::path& file, const Mesh& mesh) {
  writeFileBytes(file, formatOff(mesh));
}

}  // namespace tvm
