#include "pipeline/formats/ply_format.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <optional>
#include <vector>

#include "pipeline/formats/file_bytes.h"
#include "pipeline/formats/text_scan.h"
#include "pipeline/model/error.h"

namespace tvm {

namespace {

using namespace scan;

enum class Encoding { Ascii, LittleEndian, BigEndian };
enum class Type { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

std::optional<Type> typeNamed(std::string_view name) {
  if (name == "char" || name == "int8") return Type::Int8;
  if (name == "uchar" || name == "uint8") return Type::UInt8;
  if (name == "short" || name == "int16") return Type::Int16;
  if (name == "ushort" || name == "uint16") return Type::UInt16;
  if (name == "int" || name == "int32") return Type::Int32;
  if (name == "uint" || name == "uint32") return Type::UInt32;
  if (name == "float" || name == "float32") return Type::Float32;
  if (name == "double" || name == "float64") return Type::Float64;
  return std::nullopt;
}

size_t sizeOf(Type type) {
  switch (type) {
    case Type::Int8:
    case Type::UInt8:
      return 1;
    case Type::Int16:
    case Type::UInt16:
      return 2;
    case Type::Int32:
    case Type::UInt32:
    case Type::Float32:
      return 4;
    case Type::Float64:
      return 8;
  }
  return 0;
}

bool isIntegral(Type type) {
  return type != Type::Float32 && type != Type::Float64;
}

struct Property {
  std::string name;
  Type type = Type::Float32;
  bool isList = false;
  Type countType = Type::UInt8;
};

struct Element {
  std::string name;
  int64_t count = 0;
  std::vector<Property> properties;
};

std::vector<std::string_view> splitBlanks(std::string_view line) {
  std::vector<std::string_view> words;
  const char* p = line.data();
  const char* end = p + line.size();
  while ((p = skipBlanks(p, end)) < end) {
    const char* q = p;
    while (q < end && !isBlank(*q))
      ++q;
    words.emplace_back(p, static_cast<size_t>(q - p));
    p = q;
  }
  return words;
}

// A scalar as double, from `size` bytes in the file's byte order.
template <typename T>
T load(const char* p, bool swap) {
  unsigned char raw[sizeof(T)];
  std::memcpy(raw, p, sizeof(T));
  if (swap)
    for (size_t i = 0; i < sizeof(T) / 2; ++i)
      std::swap(raw[i], raw[sizeof(T) - 1 - i]);
  T value;
  std::memcpy(&value, raw, sizeof(T));
  return value;
}

double loadScalar(const char* p, Type type, bool swap) {
  switch (type) {
    case Type::Int8:
      return load<int8_t>(p, swap);
    case Type::UInt8:
      return load<uint8_t>(p, swap);
    case Type::Int16:
      return load<int16_t>(p, swap);
    case Type::UInt16:
      return load<uint16_t>(p, swap);
    case Type::Int32:
      return load<int32_t>(p, swap);
    case Type::UInt32:
      return load<uint32_t>(p, swap);
    case Type::Float32:
      return load<float>(p, swap);
    case Type::Float64:
      return load<double>(p, swap);
  }
  return 0;
}

// What each vertex property is: an axis, a colour channel that is kept, or other data.
// Colours are kept when red, green and blue (alpha optional) are all uchar or all float or
// double (PLY writers use one or the other; the property names are MeshLab's).
enum class Role : int8_t { Other = -1, X, Y, Z, Red, Green, Blue, Alpha };

struct VertexLayout {
  std::vector<Role> roles;  // one per property
  VertexColors::Type colorType = VertexColors::Type::UInt8;
  int colorChannels = 0;  // 3 or 4 when the colours are kept
};

VertexLayout vertexLayout(const Element& e) {
  VertexLayout layout;
  layout.roles.assign(e.properties.size(), Role::Other);
  const char* const names[] = {"x", "y", "z", "red", "green", "blue", "alpha"};
  const char* const aliases[] = {"", "", "", "diffuse_red", "diffuse_green", "diffuse_blue", ""};
  int channel[7] = {-1, -1, -1, -1, -1, -1, -1};
  for (size_t i = 0; i < e.properties.size(); ++i) {
    const Property& p = e.properties[i];
    if (p.isList) continue;
    for (int r = 0; r < 7; ++r)
      if (p.name == names[r] || p.name == aliases[r]) {
        layout.roles[i] = static_cast<Role>(r);
        if (r >= 3) channel[r] = static_cast<int>(i);
      }
  }
  const auto classOf = [&](int r) {
    const Type t = e.properties[channel[r]].type;
    return t == Type::UInt8 ? 1 : t == Type::Float32 || t == Type::Float64 ? 2 : 0;
  };
  const bool rgb = channel[3] >= 0 && channel[4] >= 0 && channel[5] >= 0 && classOf(3) != 0 &&
                   classOf(3) == classOf(4) && classOf(3) == classOf(5);
  const bool alpha = rgb && channel[6] >= 0 && classOf(6) == classOf(3);
  for (Role& role : layout.roles)
    if ((role >= Role::Red && role <= Role::Blue && !rgb) || (role == Role::Alpha && !alpha))
      role = Role::Other;
  if (rgb) {
    layout.colorType = classOf(3) == 1 ? VertexColors::Type::UInt8 : VertexColors::Type::Float32;
    layout.colorChannels = alpha ? 4 : 3;
  }
  return layout;
}

class PlyParser {
 public:
  PlyParser(std::string_view bytes, const std::string& fileName)
      : bytes_(bytes), fileName_(fileName) {}

  MeshWithAttributes parse() {
    readHeader();
    const Element* vertexElement = nullptr;
    const Element* faceElement = nullptr;
    for (const Element& e : elements_) {
      if (e.name == "vertex" && !vertexElement) vertexElement = &e;
      if (e.name == "face" && !faceElement) faceElement = &e;
    }
    if (!vertexElement) fail("no 'vertex' element in the header (expected 'element vertex N')");
    vertexCount_ = vertexElement->count;
    for (const char* axis : {"x", "y", "z"}) {
      bool found = false;
      for (const Property& p : vertexElement->properties)
        found |= p.name == axis && !p.isList;
      if (!found)
        fail(std::string("the vertex element has no scalar property '") + axis +
             "' (expected x, y and z)");
    }
    if (faceElement) faceList_ = faceListOf(*faceElement);
    layout_ = vertexLayout(*vertexElement);
    colors_.type = layout_.colorType;
    for (const Element& e : elements_) {
      checkFits(e);
      if (&e == vertexElement)
        readVertices(e);
      else if (&e == faceElement)
        readFaces(e);
      else
        skipElement(e);
    }
    if (vertexCount_ == 0) fail("empty mesh: no vertices (expected 'element vertex N' with N > 0)");
    mesh_.triangles = Eigen::Map<const Triangles>(
        triangles_.data(), static_cast<Eigen::Index>(triangles_.size() / 3), 3);
    if (mesh_.triangles.rows() == 0)
      fail("empty mesh: no faces (expected a 'face' element with polygons)");
    MeshWithAttributes out{std::move(mesh_), nullptr};
    if (!comments_.empty() || !colors_.empty()) {
      out.attributes = std::make_shared<SurfaceAttributes>();
      out.attributes->comments = std::move(comments_);
      out.attributes->colors = std::move(colors_);
    }
    return out;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw Error(fileName_ + ": " + what); }
  [[noreturn]] void failAtLine(const std::string& what) const {
    throw Error(fileName_ + ":" + std::to_string(line_) + ": " + what + ": " + quote(lineText_));
  }
  [[noreturn]] void truncated(const Element& e, int64_t item) const {
    fail("truncated: expected " + std::to_string(e.count) + " '" + e.name +
         "' elements, the data ends in element " + std::to_string(item));
  }

  // The next line (without '\n'), or nullopt at the end of the data.
  std::optional<std::string_view> nextLine() {
    if (pos_ >= bytes_.size()) return std::nullopt;
    const char* p = bytes_.data() + pos_;
    const char* end = bytes_.data() + bytes_.size();
    const char* eol = lineEnd(p, end);
    // Never past the end: `bytes_.size() - pos_` is what every size check compares with.
    pos_ = static_cast<size_t>(pastBreak(eol, end) - bytes_.data());
    ++line_;
    lineText_ = std::string_view(p, static_cast<size_t>(eol - p));
    return lineText_;
  }

  void readHeader() {
    const auto magic = nextLine();
    if (!magic || splitBlanks(*magic) != std::vector<std::string_view>{"ply"})
      fail("not a PLY file (expected 'ply' on the first line)");
    bool haveFormat = false;
    for (;;) {
      const auto line = nextLine();
      if (!line) fail("the header has no 'end_header' line");
      const std::vector<std::string_view> words = splitBlanks(*line);
      if (!words.empty() && words[0] == "comment") {
        // The text after the keyword and its one separator, as written.
        const char* text = words[0].data() + words[0].size();
        const char* stop = line->data() + line->size();
        while (stop > text && stop[-1] == '\r')
          --stop;
        if (text < stop) ++text;
        comments_.emplace_back(text, stop);
        continue;
      }
      if (words.empty() || words[0] == "obj_info") continue;
      if (words[0] == "end_header") break;
      if (words[0] == "format") {
        if (words.size() != 3)
          failAtLine("malformed format line (expected 'format <encoding> 1.0')");
        if (words[1] == "ascii")
          encoding_ = Encoding::Ascii;
        else if (words[1] == "binary_little_endian")
          encoding_ = Encoding::LittleEndian;
        else if (words[1] == "binary_big_endian")
          encoding_ = Encoding::BigEndian;
        else
          failAtLine("unknown encoding '" + std::string(words[1]) +
                     "' (expected ascii, binary_little_endian or binary_big_endian)");
        haveFormat = true;
      } else if (words[0] == "element") {
        int64_t count = -1;
        if (words.size() != 3 ||
            parseInt(words[2].data(), words[2].data() + words[2].size(), count) !=
                words[2].data() + words[2].size() ||
            count < 0)
          failAtLine("malformed element line (expected 'element <name> <count>')");
        elements_.push_back({std::string(words[1]), count, {}});
      } else if (words[0] == "property") {
        if (elements_.empty()) failAtLine("property before any element");
        Property property;
        if (words.size() == 5 && words[1] == "list") {
          const auto countType = typeNamed(words[2]);
          const auto itemType = typeNamed(words[3]);
          if (!countType || !itemType || !isIntegral(*countType))
            failAtLine(
                "malformed list property (expected 'property list <int type> <type> <name>')");
          property = {std::string(words[4]), *itemType, true, *countType};
        } else if (words.size() == 3) {
          const auto type = typeNamed(words[1]);
          if (!type) failAtLine("unknown property type '" + std::string(words[1]) + "'");
          property = {std::string(words[2]), *type, false, Type::UInt8};
        } else {
          failAtLine("malformed property line (expected 'property <type> <name>')");
        }
        elements_.back().properties.push_back(property);
      } else {
        failAtLine(
            "unknown header line (expected format, element, property, comment or end_header)");
      }
    }
    if (!haveFormat) fail("the header has no 'format' line");
  }

  int faceListOf(const Element& face) const {
    int lists = 0;
    int only = -1;
    for (size_t i = 0; i < face.properties.size(); ++i) {
      const Property& p = face.properties[i];
      if (!p.isList) continue;
      if (p.name == "vertex_indices" || p.name == "vertex_index") return static_cast<int>(i);
      ++lists;
      only = static_cast<int>(i);
    }
    if (lists == 1 && isIntegral(face.properties[only].type)) return only;
    fail("the face element has no 'vertex_indices' list property");
  }

  // The fewest bytes one item of `e` takes: binary, its scalars and list counts (a list may
  // be empty); ascii, a character and a separator per value.
  size_t minItemBytes(const Element& e) const {
    if (encoding_ == Encoding::Ascii) return 2 * std::max<size_t>(e.properties.size(), 1);
    size_t bytes = 0;
    for (const Property& p : e.properties)
      bytes += sizeOf(p.isList ? p.countType : p.type);
    return bytes;
  }

  // The element's count must fit in the data that follows before anything is sized from it
  // (the last ascii line may lack its break).
  void checkFits(const Element& e) const {
    const size_t each = minItemBytes(e);
    if (each == 0) return;  // items without data: nothing to size
    const size_t rest = bytes_.size() - pos_ + (encoding_ == Encoding::Ascii ? 1 : 0);
    if (static_cast<uint64_t>(e.count) > rest / each)
      fail("truncated: expected " + std::to_string(e.count) + " '" + e.name +
           "' elements of at least " + std::to_string(each) + " bytes each, " +
           std::to_string(bytes_.size() - pos_) + " bytes follow");
  }

  // --- binary -------------------------------------------------------------------------

  // Whether the file's byte order differs from this machine's.
  bool swapBytes() const {
    return (encoding_ == Encoding::BigEndian) != (std::endian::native == std::endian::big);
  }

  const char* need(size_t size, const Element& e, int64_t item) {
    if (bytes_.size() - pos_ < size) truncated(e, item);
    const char* p = bytes_.data() + pos_;
    pos_ += size;
    return p;
  }

  // ---  both encodings: one element item at a time ------------------------------------

  // Ascii: the current item's words; binary: nothing (values come from the byte stream).
  std::vector<std::string_view> words_;
  size_t word_ = 0;

  void beginItem(const Element& e, int64_t item) {
    if (encoding_ != Encoding::Ascii) return;
    for (;;) {
      const auto text = nextLine();
      if (!text) truncated(e, item);
      words_ = splitBlanks(*text);
      word_ = 0;
      if (!words_.empty()) return;
    }
  }

  void endItem(const Element& e) {
    if (encoding_ == Encoding::Ascii && word_ != words_.size())
      failAtLine("wrong field count: " + std::to_string(words_.size()) + " values for a '" +
                 e.name + "' element, more than its properties expect");
  }

  double value(Type type, const Element& e, int64_t item) {
    if (encoding_ != Encoding::Ascii)
      return loadScalar(need(sizeOf(type), e, item), type, swapBytes());
    if (word_ >= words_.size())
      failAtLine("wrong field count: " + std::to_string(words_.size()) + " values for a '" +
                 e.name + "' element, fewer than its properties expect");
    const std::string_view w = words_[word_++];
    const char* end = w.data() + w.size();
    if (isIntegral(type)) {
      int64_t v = 0;
      if (parseInt(w.data(), end, v) != end)
        failAtLine("malformed integer '" + std::string(w) + "' in a '" + e.name + "' element");
      return static_cast<double>(v);
    }
    if (type == Type::Float32) {
      float v = 0;
      if (parseFloat(w.data(), end, v) != end)
        failAtLine("malformed number '" + std::string(w) + "' in a '" + e.name + "' element");
      return v;
    }
    double v = 0;
    if (parseDouble(w.data(), end, v) != end)
      failAtLine("malformed number '" + std::string(w) + "' in a '" + e.name + "' element");
    return v;
  }

  int64_t listCount(const Property& p, const Element& e, int64_t item) {
    const double count = value(p.countType, e, item);
    if (count < 0) {
      const std::string what =
          "negative list count in '" + e.name + "' element " + std::to_string(item);
      if (encoding_ == Encoding::Ascii) failAtLine(what);
      fail(what);
    }
    return static_cast<int64_t>(count);
  }

  std::string where(const Element& e, int64_t item) const {
    return "'" + e.name + "' element " + std::to_string(item);
  }

  [[noreturn]] void failItem(const std::string& what) const {
    if (encoding_ == Encoding::Ascii) failAtLine(what);
    fail(what);
  }

  void readVertices(const Element& e) {
    if (vertexCount_ > INT32_MAX)  // indices are int32
      fail("the header says " + std::to_string(vertexCount_) + " vertices (expected at most " +
           std::to_string(INT32_MAX) + ")");
    mesh_.vertices.resize(e.count, 3);  // checkFits: the data holds them
    if (layout_.colorChannels > 0) colors_.values.resize(e.count, layout_.colorChannels);
    const bool bytes = colors_.type == VertexColors::Type::UInt8;
    for (int64_t i = 0; i < e.count; ++i) {
      beginItem(e, i);
      for (size_t pi = 0; pi < e.properties.size(); ++pi) {
        const Property& p = e.properties[pi];
        if (p.isList) {
          const int64_t n = listCount(p, e, i);
          for (int64_t k = 0; k < n; ++k)
            value(p.type, e, i);
          continue;
        }
        const double v = value(p.type, e, i);
        const int role = static_cast<int>(layout_.roles[pi]);
        if (role < 0) continue;
        const float f = static_cast<float>(v);
        if (role >= 3) {
          colors_.values(i, role - 3) = bytes ? std::clamp(f, 0.0f, 255.0f) : f;
          continue;
        }
        if (!std::isfinite(f))
          failItem("coordinate " + p.name + " of " + where(e, i) +
                   " is not finite (expected a finite number)");
        mesh_.vertices(i, role) = f;
      }
      endItem(e);
    }
  }

  void readFaces(const Element& e) {
    std::vector<int32_t> corners;
    // A guess: a triangle's worth of indices per face, as far as the data holds them.
    const size_t triangleBytes =
        minItemBytes(e) +
        3 * (encoding_ == Encoding::Ascii ? 2 : sizeOf(e.properties[faceList_].type));
    triangles_.reserve(
        std::min(static_cast<size_t>(e.count), (bytes_.size() - pos_) / triangleBytes + 1) * 3);
    for (int64_t i = 0; i < e.count; ++i) {
      beginItem(e, i);
      for (size_t pi = 0; pi < e.properties.size(); ++pi) {
        const Property& p = e.properties[pi];
        if (static_cast<int>(pi) != faceList_) {
          const int64_t n = p.isList ? listCount(p, e, i) : 1;
          for (int64_t k = 0; k < n; ++k)
            value(p.type, e, i);
          continue;
        }
        const int64_t n = listCount(p, e, i);
        corners.clear();
        for (int64_t k = 0; k < n; ++k) {
          const double index = value(p.type, e, i);
          // Negated, so a NaN (a float index list) fails too instead of reaching the cast.
          if (!(index >= 0 && index < static_cast<double>(vertexCount_)))
            failItem("vertex index " + std::to_string(static_cast<int64_t>(index)) + " of " +
                     where(e, i) + " out of range (expected 0.." +
                     std::to_string(vertexCount_ - 1) + ")");
          corners.push_back(static_cast<int32_t>(index));
        }
        if (n < 3)
          failItem(where(e, i) + " has " + std::to_string(n) + " corners (expected at least 3)");
        for (size_t k = 2; k < corners.size(); ++k)
          triangles_.insert(triangles_.end(), {corners[0], corners[k - 1], corners[k]});
      }
      endItem(e);
    }
  }

  void skipElement(const Element& e) {
    // Fixed-size items in a binary file are skipped in one step.
    bool fixed = encoding_ != Encoding::Ascii;
    size_t stride = 0;
    for (const Property& p : e.properties) {
      fixed &= !p.isList;
      stride += sizeOf(p.type);
    }
    if (fixed) {
      const size_t total = stride * static_cast<size_t>(e.count);  // checkFits: no overflow
      if (bytes_.size() - pos_ < total)
        truncated(e, static_cast<int64_t>((bytes_.size() - pos_) / std::max<size_t>(stride, 1)));
      pos_ += total;
      return;
    }
    for (int64_t i = 0; i < e.count; ++i) {
      beginItem(e, i);
      for (const Property& p : e.properties) {
        const int64_t n = p.isList ? listCount(p, e, i) : 1;
        for (int64_t k = 0; k < n; ++k)
          value(p.type, e, i);
      }
      endItem(e);
    }
  }

  std::string_view bytes_;
  const std::string& fileName_;
  size_t pos_ = 0;
  int64_t line_ = 0;
  std::string_view lineText_;
  Encoding encoding_ = Encoding::Ascii;
  std::vector<Element> elements_;
  int faceList_ = -1;
  int64_t vertexCount_ = 0;
  VertexLayout layout_;  // of the vertex element's properties
  std::vector<std::string> comments_;
  VertexColors colors_;
  Mesh mesh_;
  std::vector<int32_t> triangles_;
};

}  // namespace

MeshWithAttributes parsePlyWithAttributes(std::string_view bytes, const std::string& fileName) {
  return PlyParser(bytes, fileName).parse();
}

Mesh parsePly(std::string_view bytes, const std::string& fileName) {
  return std::move(parsePlyWithAttributes(bytes, fileName).mesh);
}

MeshWithAttributes readPlyWithAttributes(const std::filesystem::path& file) {
  const std::string_view bytes = readFileReused(file);
  MeshWithAttributes out = parsePlyWithAttributes(bytes, file.string());
  if (out.attributes) out.attributes->sourceFolder = std::filesystem::absolute(file).parent_path();
  return out;
}

Mesh readPly(const std::filesystem::path& file) {
  return std::move(readPlyWithAttributes(file).mesh);
}

}  // namespace tvm
