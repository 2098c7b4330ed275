#include "pipeline/model/surface_attributes.h"

#include <algorithm>
#include <cmath>

#include "pipeline/model/error.h"

namespace tvm {

uint8_t VertexColors::byte(Eigen::Index v, int c) const {
  if (c >= values.cols()) return 255;
  const float value = values(v, c);
  const float scaled = type == Type::UInt8 ? value : value * 255.0f;
  if (!(scaled > 0.0f)) return 0;  // NaN too
  return static_cast<uint8_t>(std::lround(std::min(scaled, 255.0f)));
}

std::vector<TriangleRange> SurfaceAttributes::ranges(FaceStatement::Kind kind,
                                                     int32_t triangleCount) const {
  std::vector<TriangleRange> out;
  std::string name;
  int32_t start = 0;
  for (const FaceStatement& s : statements) {
    if (s.kind != kind) continue;
    const int32_t at = std::clamp(s.first, start, triangleCount);
    if (at > start) out.push_back({start, at, name});
    start = at;
    name = s.value;  // a later statement at the same triangle wins
  }
  if (triangleCount > start) out.push_back({start, triangleCount, name});
  return out;
}

namespace {

// Every index in `corners` is −1 or names one of `count` entries.
void checkCorners(const Triangles& corners, Eigen::Index triangles, Eigen::Index count,
                  const std::string& where, const char* what) {
  if (corners.rows() == 0) return;
  if (corners.rows() != triangles)
    throw Error(where + ": " + std::to_string(corners.rows()) + " triangles of " + what +
                " indices for " + std::to_string(triangles) + " triangles (expected one each)");
  const int32_t low = corners.minCoeff();
  const int32_t high = corners.maxCoeff();
  if (low < -1 || high >= count)
    throw Error(where + ": " + what + " index out of range (expected -1.." +
                std::to_string(count - 1) + ")");
}

}  // namespace

void SurfaceAttributes::check(Eigen::Index vertexCount, Eigen::Index triangleCount,
                              const std::string& where) const {
  checkCorners(texCorners, triangleCount, texCoords.rows(), where, "texture coordinate");
  checkCorners(normalCorners, triangleCount, normals.rows(), where, "normal");
  if (texCoords.rows() > 0 && (texCoords.cols() < 1 || texCoords.cols() > 3))
    throw Error(where + ": texture coordinates of " + std::to_string(texCoords.cols()) +
                " components (expected 1 to 3)");
  if (!colors.empty() && (colors.values.rows() != vertexCount ||
                          (colors.values.cols() != 3 && colors.values.cols() != 4)))
    throw Error(where + ": " + std::to_string(colors.values.rows()) + " × " +
                std::to_string(colors.values.cols()) + " colours for " +
                std::to_string(vertexCount) + " vertices (expected one rgb or rgba each)");
  int32_t previous = 0;
  for (const FaceStatement& s : statements) {
    if (s.first < previous || s.first > triangleCount)
      throw Error(where + ": a face statement at triangle " + std::to_string(s.first) +
                  " (expected increasing positions within 0.." + std::to_string(triangleCount) +
                  ")");
    previous = s.first;
  }
}

}  // namespace tvm
