// The writing half of ply_format.h.
#include <bit>
#include <cstring>

#include "pipeline/formats/file_bytes.h"
#include "pipeline/formats/ply_format.h"
#include "pipeline/formats/text_scan.h"

namespace tvm {

namespace {

template <typename T>
void appendRaw(std::string& out, T value) {
  unsigned char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  if constexpr (std::endian::native == std::endian::big)
    for (size_t i = 0; i < sizeof(T) / 2; ++i)
      std::swap(raw[i], raw[sizeof(T) - 1 - i]);
  out.append(reinterpret_cast<const char*>(raw), sizeof(T));
}

std::string header(const Points& vertices, const Triangles& triangles, bool ascii,
                   const SurfaceAttributes* attributes) {
  std::string out = "ply\nformat ";
  out += ascii ? "ascii" : "binary_little_endian";
  out += " 1.0\n";
  if (attributes && !attributes->comments.empty()) {
    for (const std::string& comment : attributes->comments)
      out += "comment " + comment + '\n';
  } else {
    out += "comment written by TVM Studio\n";
  }
  out += "element vertex ";
  out += std::to_string(vertices.rows());
  out += "\nproperty float x\nproperty float y\nproperty float z\n";
  if (attributes && attributes->hasColors()) {
    const VertexColors& colors = attributes->colors;
    const char* type = colors.type == VertexColors::Type::UInt8 ? "uchar" : "float";
    for (const char* channel : {"red", "green", "blue", "alpha"}) {
      if (channel[0] == 'a' && !colors.hasAlpha()) break;
      out += std::string("property ") + type + ' ' + channel + '\n';
    }
  }
  out += "element face ";
  out += std::to_string(triangles.rows());
  out += "\nproperty list uchar int vertex_indices\nend_header\n";
  return out;
}

void appendColor(std::string& out, const VertexColors& colors, Eigen::Index v, bool ascii) {
  const bool bytes = colors.type == VertexColors::Type::UInt8;
  for (Eigen::Index c = 0; c < colors.values.cols(); ++c) {
    if (ascii) {
      out += ' ';
      if (bytes)
        scan::appendInt(out, colors.byte(v, static_cast<int>(c)));
      else
        scan::appendFloat(out, colors.values(v, c));
    } else if (bytes) {
      out += static_cast<char>(colors.byte(v, static_cast<int>(c)));
    } else {
      appendRaw<float>(out, colors.values(v, c));
    }
  }
}

}  // namespace

std::string formatPly(const Points& vertices, const Triangles& triangles, PlyEncoding encoding,
                      const SurfaceAttributes* attributes) {
  const bool ascii = encoding == PlyEncoding::Ascii;
  const VertexColors* colors =
      attributes && attributes->hasColors() ? &attributes->colors : nullptr;
  std::string out = header(vertices, triangles, ascii, attributes);
  out.reserve(out.size() + static_cast<size_t>(vertices.rows()) * (ascii ? 56 : 28) +
              static_cast<size_t>(triangles.rows()) * (ascii ? 24 : 13));
  for (Eigen::Index i = 0; i < vertices.rows(); ++i) {
    for (int c = 0; c < 3; ++c) {
      if (ascii) {
        if (c) out += ' ';
        scan::appendFloat(out, vertices(i, c));
      } else {
        appendRaw<float>(out, vertices(i, c));
      }
    }
    if (colors) appendColor(out, *colors, i, ascii);
    if (ascii) out += '\n';
  }
  for (Eigen::Index i = 0; i < triangles.rows(); ++i) {
    if (ascii)
      out += '3';
    else
      out += static_cast<char>(3);
    for (int c = 0; c < 3; ++c) {
      if (ascii) {
        out += ' ';
        scan::appendInt(out, triangles(i, c));
      } else {
        appendRaw<int32_t>(out, triangles(i, c));
      }
    }
    if (ascii) out += '\n';
  }
  return out;
}

std::string formatPly(const Mesh& mesh, PlyEncoding encoding) {
  return formatPly(mesh.vertices, mesh.triangles, encoding, nullptr);
}

void writePly(const std::filesystem::path& file, const Points& vertices, const Triangles& triangles,
              PlyEncoding encoding, const SurfaceAttributes* attributes) {
  writeFileBytes(file, formatPly(vertices, triangles, encoding, attributes));
}

void writePly(const std::filesystem::path& file, const Mesh& mesh, PlyEncoding encoding) {
  writePly(file, mesh.vertices, mesh.triangles, encoding, nullptr);
}

}  // namespace tvm
