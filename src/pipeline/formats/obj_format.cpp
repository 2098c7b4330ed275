#include "pipeline/formats/obj_format.h"

#include <cstdint>
#include <vector>

#include "pipeline/formats/file_bytes.h"
#include "pipeline/formats/text_scan.h"
#include "pipeline/model/error.h"

namespace tvm {

namespace {

using namespace scan;

// Arrays kept per thread: a loader parsing frame after frame then touches no fresh memory
// except the mesh it returns (fresh pages are slow on virtual machines).
struct ObjScratch {
  std::vector<float> coords;           // x y z per vertex
  std::vector<int32_t> indices;        // 3 per triangle, 0-based
  std::vector<float> texValues;        // u v w per texture coordinate (missing: 0)
  std::vector<float> normalValues;     // x y z per normal
  std::vector<float> colorValues;      // r g b a per vertex, once any vertex has one
  std::vector<int32_t> texIndices;     // 3 per triangle once any corner has one (−1)
  std::vector<int32_t> normalIndices;  // likewise

  void clear() {
    // Beyond this a scratch array is given back rather than kept for the next file.
    constexpr size_t keepAtMost = size_t{16} << 20;
    for (auto* v : {&coords, &texValues, &normalValues, &colorValues})
      if (v->capacity() > keepAtMost) std::vector<float>().swap(*v);
    for (auto* v : {&indices, &texIndices, &normalIndices})
      if (v->capacity() > keepAtMost) std::vector<int32_t>().swap(*v);
    for (auto* v : {&coords, &texValues, &normalValues, &colorValues})
      v->clear();
    for (auto* v : {&indices, &texIndices, &normalIndices})
      v->clear();
  }
};

// One kind of index a face corner carries (vertex, texture coordinate, normal): what it
// counts, and the largest positive index and where it was, checked once the count is final
// (a face may name an entry defined further down).
struct IndexKind {
  const char* what;    // "face", "texture coordinate", "normal"
  const char* things;  // "vertices", ...
  int64_t maxPositive = 0;
  int64_t line = 0;
  std::string_view lineText;
};

struct Corner {
  int32_t v = 0, t = -1, n = -1;
};

class ObjParser {
 public:
  ObjParser(const std::string& name, ObjScratch& scratch) : fileName_(name), s_(scratch) {
    s_.clear();
  }

  MeshWithAttributes parse(std::string_view text) {
    // Rough guesses from typical line lengths: avoids most regrowth without overcommitting.
    s_.coords.reserve(text.size() / 24);
    s_.indices.reserve(text.size() / 12);
    const char* p = text.data();
    const char* const end = p + text.size();
    while (p < end) {
      ++lineNumber_;
      const char* eol = lineEnd(p, end);
      lineStart_ = p;
      lineStop_ = eol;
      const char* s = skipBlanks(p, eol);
      if (s < eol) statement(s, eol);
      p = pastBreak(eol, end);
    }
    checkForwardIndex(vertexKind_, vertexCount());
    checkForwardIndex(texKind_, static_cast<int64_t>(s_.texValues.size() / 3));
    checkForwardIndex(normalKind_, static_cast<int64_t>(s_.normalValues.size() / 3));
    if (vertexCount() == 0)
      throw Error(fileName_ + ": empty mesh: no vertices (expected 'v' lines)");
    if (s_.indices.empty())
      throw Error(fileName_ + ": empty mesh: no faces (expected 'f' lines with 3 or more corners)");
    return result();
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw Error(fileName_ + ":" + std::to_string(lineNumber_) + ": " + what + ": " +
                quote({lineStart_, static_cast<size_t>(lineStop_ - lineStart_)}));
  }

  static bool endsField(const char* p, const char* end) {
    return p == end || isBlank(*p) || *p == '#';
  }

  int64_t vertexCount() const { return static_cast<int64_t>(s_.coords.size() / 3); }
  int64_t triangleCount() const { return static_cast<int64_t>(s_.indices.size() / 3); }

  void statement(const char* s, const char* eol) {
    if (s[0] == '#') {
      // The comment lines before the first statement are the file's header.
      if (inHeader_) extras_.comments.emplace_back(s + 1, withoutCarriageReturn(s + 1, eol));
      return;
    }
    inHeader_ = false;
    const bool bare = endsField(s + 1, eol);
    if (s[0] == 'v') {
      if (bare) return vertex(s + 1, eol);
      if (s[1] == 't' && endsField(s + 2, eol)) return texCoord(s + 2, eol);
      if (s[1] == 'n' && endsField(s + 2, eol)) return normal(s + 2, eol);
    } else if (s[0] == 'f' && bare) {
      return face(s + 1, eol);
    }
    if (bare && (s[0] == 'g' || s[0] == 'o' || s[0] == 's')) {
      using Kind = FaceStatement::Kind;
      const Kind kind = s[0] == 'g' ? Kind::Group : s[0] == 'o' ? Kind::Object : Kind::Smoothing;
      return faceStatement(kind, s + 1, eol);
    }
    const std::string_view word = tokenAt(s, eol);
    if (word == "usemtl") return faceStatement(FaceStatement::Kind::Material, s + 6, eol);
    if (word == "mtllib") extras_.materialLibraries.push_back(restOfLine(s + 6, eol));
    // Everything else (l, p, vp, curves, ...) is ignored.
  }

  static const char* withoutCarriageReturn(const char* p, const char* eol) {
    while (eol > p && eol[-1] == '\r')
      --eol;
    return eol;
  }

  // The text after a keyword: without surrounding blanks or a trailing " # comment".
  static std::string restOfLine(const char* p, const char* eol) {
    p = skipBlanks(p, eol);
    const char* stop = p;
    for (const char* q = p; q < eol; ++q) {
      if (*q == '#' && (q == p || isBlank(q[-1]))) break;
      if (!isBlank(*q)) stop = q + 1;
    }
    return {p, static_cast<size_t>(stop - p)};
  }

  void faceStatement(FaceStatement::Kind kind, const char* p, const char* eol) {
    extras_.statements.push_back({kind, static_cast<int32_t>(triangleCount()), restOfLine(p, eol)});
  }

  // Up to `capacity` numbers after a keyword; returns how many there were (any count).
  int numbers(const char* p, const char* end, float* values, int capacity) const {
    int count = 0;
    for (;;) {
      p = skipBlanks(p, end);
      if (p == end || *p == '#') break;
      float value = 0;
      const char* q = parseFloat(p, end, value);
      if (!q || !endsField(q, end))
        fail("malformed number '" + std::string(tokenAt(p, end)) + "' (expected a decimal number)");
      if (count < capacity) values[count] = value;
      ++count;
      p = q;
    }
    return count;
  }

  void requireFinite(const float* values, int count, const char* names, const char* what) const {
    for (int i = 0; i < count; ++i)
      if (!std::isfinite(values[i]))
        fail(std::string(what) + " " + names[i] + " is not finite (expected a finite number)");
  }

  void vertex(const char* p, const char* end) {
    float values[7];
    const int count = numbers(p, end, values, 7);
    if (count < 3 || count > 7)
      fail("wrong field count: " + std::to_string(count) +
           " numbers after 'v' (expected x y z, optionally w or r g b)");
    requireFinite(values, 3, "xyz", "coordinate");
    // Six numbers are x y z r g b, seven x y z r g b a (the colour extension); four are
    // x y z w, whose w (rational curves only) is not kept.
    const int channels = count >= 6 ? count - 3 : 0;
    if (channels > 0 || !s_.colorValues.empty()) vertexColor(values + 3, channels);
    s_.coords.insert(s_.coords.end(), values, values + 3);
  }

  void vertexColor(const float* rgba, int channels) {
    requireFinite(rgba, channels, "rgba", "colour");
    // The first coloured vertex gives the ones before it white.
    if (s_.colorValues.empty()) s_.colorValues.assign(s_.coords.size() / 3 * 4, 1.0f);
    colorChannels_ = std::max(colorChannels_, channels);
    const float white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    s_.colorValues.insert(s_.colorValues.end(), rgba, rgba + channels);
    s_.colorValues.insert(s_.colorValues.end(), white + channels, white + 4);
  }

  void texCoord(const char* p, const char* end) {
    float values[3] = {0.0f, 0.0f, 0.0f};
    const int count = numbers(p, end, values, 3);
    if (count < 1 || count > 3)
      fail("wrong field count: " + std::to_string(count) +
           " numbers after 'vt' (expected u, u v or u v w)");
    requireFinite(values, count, "uvw", "texture coordinate");
    texComponents_ = std::max(texComponents_, count);
    s_.texValues.insert(s_.texValues.end(), values, values + 3);
  }

  void normal(const char* p, const char* end) {
    float values[3];
    const int count = numbers(p, end, values, 3);
    if (count != 3)
      fail("wrong field count: " + std::to_string(count) + " numbers after 'vn' (expected x y z)");
    requireFinite(values, 3, "xyz", "normal");
    s_.normalValues.insert(s_.normalValues.end(), values, values + 3);
  }

  // `value` (1-based, or negative from the end of the `countSoFar` entries so far) as a
  // 0-based index; `text` is the index as written (parseInt clamps beyond ±2^62). This runs
  // for every corner: the common case inline, the rest (and every message) out of line.
  int32_t resolve(int64_t value, int64_t countSoFar, IndexKind& kind, const char* text,
                  const char* textEnd) {
    if (value > 0 && value <= INT32_MAX) [[likely]] {
      if (value > kind.maxPositive) {
        kind.maxPositive = value;
        kind.line = lineNumber_;
        kind.lineText = {lineStart_, static_cast<size_t>(lineStop_ - lineStart_)};
      }
      return static_cast<int32_t>(value - 1);
    }
    return resolveRare(value, countSoFar, kind, {text, static_cast<size_t>(textEnd - text)});
  }

  [[gnu::noinline]] int32_t resolveRare(int64_t value, int64_t countSoFar, const IndexKind& kind,
                                        std::string_view text) const {
    const std::string what = std::string(kind.what) + " index ";
    if (value == 0)
      fail(what + "0 (OBJ indices start at 1, or -1 for the last of the " + kind.things + ")");
    if (value > 0)
      fail(what + std::string(text) + " out of range (expected at most " +
           std::to_string(INT32_MAX) + ")");
    if (-value > countSoFar)
      fail(what + std::string(text) + " out of range (expected -1..-" + std::to_string(countSoFar) +
           ": " + std::to_string(countSoFar) + " " + kind.things + " so far)");
    return static_cast<int32_t>(countSoFar + value);
  }

  void checkForwardIndex(const IndexKind& kind, int64_t count) {
    if (kind.maxPositive <= count) return;
    lineNumber_ = kind.line;
    lineStart_ = kind.lineText.data();
    lineStop_ = lineStart_ + kind.lineText.size();
    fail(std::string(kind.what) + " index " + std::to_string(kind.maxPositive) +
         " out of range (expected 1.." + std::to_string(count) + ": the file has " +
         std::to_string(count) + " " + kind.things + ")");
  }

  [[noreturn]] void badCorner(const char* p, const char* end) const {
    fail("malformed face index '" + std::string(tokenAt(p, end)) +
         "' (expected i, i/t, i//n or i/t/n)");
  }

  // The counts a face's negative indices are relative to.
  struct Counts {
    int64_t vertices, texCoords, normals;
  };

  // One optional "/index" part of a corner; returns past it.
  const char* cornerPart(const char* cornerStart, const char* q, const char* end,
                         int64_t countSoFar, IndexKind& kind, int32_t& out) {
    if (q < end && (isDigit(*q) || *q == '-' || *q == '+')) {
      int64_t value = 0;
      const char* r = parseInt(q, end, value);
      if (!r) badCorner(cornerStart, end);
      out = resolve(value, countSoFar, kind, q, r);
      return r;
    }
    return q;
  }

  // One face corner "i", "i/t", "i//n" or "i/t/n".
  const char* corner(const char* p, const char* end, const Counts& counts, Corner& c) {
    int64_t value = 0;
    const char* q = parseInt(p, end, value);
    if (!q)
      fail("malformed face index '" + std::string(tokenAt(p, end)) + "' (expected an integer)");
    c.v = resolve(value, counts.vertices, vertexKind_, p, q);
    if (q < end && *q == '/') [[unlikely]] {
      q = cornerPart(p, q + 1, end, counts.texCoords, texKind_, c.t);
      if (q < end && *q == '/') q = cornerPart(p, q + 1, end, counts.normals, normalKind_, c.n);
    }
    if (!endsField(q, end)) badCorner(p, end);
    return q;
  }

  // The first corner with a texture (normal) index starts its array: −1 for the corners
  // before it.
  void startCornerArrays(const Corner& c) {
    if (c.t >= 0 && !texActive_) {
      s_.texIndices.assign(s_.indices.size(), -1);
      texActive_ = true;
    }
    if (c.n >= 0 && !normalActive_) {
      s_.normalIndices.assign(s_.indices.size(), -1);
      normalActive_ = true;
    }
  }

  static void push3(std::vector<int32_t>& v, int32_t a, int32_t b, int32_t c) {
    v.push_back(a);
    v.push_back(b);
    v.push_back(c);
  }

  void emit(const Corner& a, const Corner& b, const Corner& c) {
    push3(s_.indices, a.v, b.v, c.v);
    if (texActive_) push3(s_.texIndices, a.t, b.t, c.t);
    if (normalActive_) push3(s_.normalIndices, a.n, b.n, c.n);
  }

  [[noreturn]] void tooFewCorners(int count) const {
    fail("wrong field count: " + std::to_string(count) +
         " corners after 'f' (expected at least 3)");
  }

  // A face of plain vertex indices in a file without texture or normal indices so far (the
  // geometry-only files the loader reads most): no corner attributes to carry. False, with
  // nothing kept, at the first corner that has more than a vertex index.
  bool plainFace(const char* p, const char* end) {
    const int64_t vertices = vertexCount();
    const size_t before = s_.indices.size();
    int32_t first = 0, previous = 0;
    int count = 0;
    for (;;) {
      p = skipBlanks(p, end);
      if (p == end || *p == '#') break;
      int64_t value = 0;
      const char* q = parseInt(p, end, value);
      if (!q)
        fail("malformed face index '" + std::string(tokenAt(p, end)) + "' (expected an integer)");
      if (q < end && *q == '/') {
        s_.indices.resize(before);
        return false;
      }
      if (!endsField(q, end)) badCorner(p, end);
      const int32_t index = resolve(value, vertices, vertexKind_, p, q);
      if (count == 0) {
        first = index;
      } else if (count >= 2) {
        push3(s_.indices, first, previous, index);
      }
      previous = index;
      ++count;
      p = q;
    }
    if (count < 3) tooFewCorners(count);
    return true;
  }

  void face(const char* p, const char* end) {
    if (!texActive_ && !normalActive_ && plainFace(p, end)) return;
    const Counts counts{vertexCount(), static_cast<int64_t>(s_.texValues.size() / 3),
                        static_cast<int64_t>(s_.normalValues.size() / 3)};
    Corner first, previous;
    int count = 0;
    for (;;) {
      p = skipBlanks(p, end);
      if (p == end || *p == '#') break;
      Corner c;
      p = corner(p, end, counts, c);
      if ((c.t >= 0 && !texActive_) || (c.n >= 0 && !normalActive_)) [[unlikely]]
        startCornerArrays(c);
      if (count == 0) {
        first = c;
      } else if (count >= 2) {
        emit(first, previous, c);
      }
      previous = c;
      ++count;
    }
    if (count < 3) tooFewCorners(count);
  }

  MeshWithAttributes result();

  const std::string& fileName_;
  ObjScratch& s_;
  const char* lineStart_ = nullptr;
  const char* lineStop_ = nullptr;
  int64_t lineNumber_ = 0;
  IndexKind vertexKind_{"face", "vertices", 0, 0, {}};
  IndexKind texKind_{"texture coordinate", "texture coordinates", 0, 0, {}};
  IndexKind normalKind_{"normal", "normals", 0, 0, {}};
  bool texActive_ = false, normalActive_ = false, inHeader_ = true;
  int texComponents_ = 0, colorChannels_ = 0;
  SurfaceAttributes extras_;  // comments, mtllib names and face statements as they come
};

template <typename Matrix, typename T>
Matrix packed(const std::vector<T>& values, Eigen::Index stride, Eigen::Index columns) {
  const Eigen::Index rows = static_cast<Eigen::Index>(values.size()) / stride;
  using Source = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  return Eigen::Map<const Source>(values.data(), rows, stride).leftCols(columns);
}

MeshWithAttributes ObjParser::result() {
  MeshWithAttributes out;
  out.mesh.vertices = Eigen::Map<const Points>(s_.coords.data(), vertexCount(), 3);
  out.mesh.triangles = Eigen::Map<const Triangles>(s_.indices.data(), triangleCount(), 3);
  const bool any = !s_.texValues.empty() || !s_.normalValues.empty() || colorChannels_ > 0 ||
                   !extras_.comments.empty() || !extras_.materialLibraries.empty() ||
                   !extras_.statements.empty();
  if (!any) return out;
  auto attributes = std::make_shared<SurfaceAttributes>(std::move(extras_));
  if (!s_.texValues.empty())
    attributes->texCoords = packed<TexCoords>(s_.texValues, 3, texComponents_);
  if (texActive_)
    attributes->texCorners = Eigen::Map<const Triangles>(s_.texIndices.data(), triangleCount(), 3);
  if (!s_.normalValues.empty()) attributes->normals = packed<Points>(s_.normalValues, 3, 3);
  if (normalActive_)
    attributes->normalCorners =
        Eigen::Map<const Triangles>(s_.normalIndices.data(), triangleCount(), 3);
  if (colorChannels_ > 0) {
    attributes->colors.type = VertexColors::Type::Float32;
    attributes->colors.values =
        packed<decltype(attributes->colors.values)>(s_.colorValues, 4, colorChannels_);
  }
  out.attributes = std::move(attributes);
  return out;
}

}  // namespace

MeshWithAttributes parseObjWithAttributes(std::string_view text, const std::string& fileName) {
  thread_local ObjScratch scratch;
  ObjParser parser(fileName, scratch);
  return parser.parse(text);
}

Mesh parseObj(std::string_view text, const std::string& fileName) {
  return std::move(parseObjWithAttributes(text, fileName).mesh);
}

MeshWithAttributes readObjWithAttributes(const std::filesystem::path& file) {
  const std::string_view bytes = readFileReused(file);
  MeshWithAttributes out = parseObjWithAttributes(bytes, file.string());
  if (out.attributes) out.attributes->sourceFolder = std::filesystem::absolute(file).parent_path();
  return out;
}

Mesh readObj(const std::filesystem::path& file) {
  return std::move(readObjWithAttributes(file).mesh);
}

}  // namespace tvm
