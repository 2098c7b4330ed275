// The writing half of obj_format.h.
#include "pipeline/formats/file_bytes.h"
#include "pipeline/formats/obj_format.h"
#include "pipeline/formats/text_scan.h"

namespace tvm {

namespace {

const char* keyword(FaceStatement::Kind kind) {
  switch (kind) {
    case FaceStatement::Kind::Group:
      return "g";
    case FaceStatement::Kind::Object:
      return "o";
    case FaceStatement::Kind::Smoothing:
      return "s";
    case FaceStatement::Kind::Material:
      break;
  }
  return "usemtl";
}

void appendRow(std::string& text, const char* key, const float* values, Eigen::Index count) {
  text += key;
  for (Eigen::Index c = 0; c < count; ++c) {
    text += ' ';
    scan::appendFloat(text, values[c]);
  }
  text += '\n';
}

void appendHeader(std::string& text, const SurfaceAttributes& a) {
  for (const std::string& comment : a.comments)
    text += '#' + comment + '\n';
  for (const std::string& library : a.materialLibraries)
    text += "mtllib " + library + '\n';
}

void appendVertices(std::string& text, const Points& vertices, const SurfaceAttributes* a) {
  const VertexColors* colors = a && a->hasColors() ? &a->colors : nullptr;
  for (Eigen::Index i = 0; i < vertices.rows(); ++i) {
    text += 'v';
    for (int c = 0; c < 3; ++c) {
      text += ' ';
      scan::appendFloat(text, vertices(i, c));
    }
    if (colors) {
      // OBJ's colours are 0 … 1; bytes (from a PLY frame made in memory) are scaled.
      const float scale = colors->type == VertexColors::Type::UInt8 ? 1.0f / 255.0f : 1.0f;
      for (Eigen::Index c = 0; c < colors->values.cols(); ++c) {
        text += ' ';
        scan::appendFloat(text, colors->values(i, c) * scale);
      }
    }
    text += '\n';
  }
  if (!a) return;
  for (Eigen::Index i = 0; i < a->texCoords.rows(); ++i)
    appendRow(text, "vt", a->texCoords.row(i).data(), a->texCoords.cols());
  for (Eigen::Index i = 0; i < a->normals.rows(); ++i)
    appendRow(text, "vn", a->normals.row(i).data(), 3);
}

void appendStatement(std::string& text, const FaceStatement& s) {
  text += keyword(s.kind);
  if (!s.value.empty()) text += ' ' + s.value;
  text += '\n';
}

void appendFaces(std::string& text, const Triangles& triangles, const SurfaceAttributes* a) {
  const bool tex = a && a->hasTexture();
  const bool normals = a && a->hasNormals();
  size_t next = 0;  // the next statement to write
  const size_t statements = a ? a->statements.size() : 0;
  for (Eigen::Index i = 0; i < triangles.rows(); ++i) {
    for (; next < statements && a->statements[next].first <= i; ++next)
      appendStatement(text, a->statements[next]);
    text += 'f';
    for (int c = 0; c < 3; ++c) {
      text += ' ';
      scan::appendInt(text, int64_t{triangles(i, c)} + 1);
      const int32_t t = tex ? a->texCorners(i, c) : -1;
      const int32_t n = normals ? a->normalCorners(i, c) : -1;
      if (t >= 0) {
        text += '/';
        scan::appendInt(text, int64_t{t} + 1);
      }
      if (n >= 0) {
        text += t >= 0 ? "/" : "//";
        scan::appendInt(text, int64_t{n} + 1);
      }
    }
    text += '\n';
  }
  for (; next < statements; ++next)
    appendStatement(text, a->statements[next]);
}

}  // namespace

std::string formatObj(const Points& vertices, const Triangles& triangles,
                      const SurfaceAttributes* attributes) {
  std::string text;
  const size_t extra =
      attributes ? static_cast<size_t>(attributes->texCoords.rows() * 24 +
                                       attributes->normals.rows() * 36 + triangles.rows() * 24)
                 : 0;
  text.reserve(static_cast<size_t>(vertices.rows()) * 40 +
               static_cast<size_t>(triangles.rows()) * 24 + extra);
  if (attributes) appendHeader(text, *attributes);
  appendVertices(text, vertices, attributes);
  appendFaces(text, triangles, attributes);
  return text;
}

std::string formatObj(const Mesh& mesh) {
  return formatObj(mesh.vertices, mesh.triangles, nullptr);
}

void writeObj(const std::filesystem::path& file, const Points& vertices, const Triangles& triangles,
              const SurfaceAttributes* attributes) {
  writeFileBytes(file, formatObj(vertices, triangles, attributes));
}

void writeObj(const std::filesystem::path& file, const Mesh& mesh) {
  writeObj(file, mesh.vertices, mesh.triangles, nullptr);
}

}  // namespace tvm
