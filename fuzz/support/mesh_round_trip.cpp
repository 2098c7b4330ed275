#include "support/mesh_round_trip.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace tvm::fuzz {

namespace {

[[noreturn]] void mismatch(const char* what, const char* part) {
  std::fprintf(stderr, "%s: the round trip changed %s\n", what, part);
  std::abort();
}

bool sameFloats(const float* a, const float* b, size_t n) {
  for (size_t i = 0; i < n; ++i)
    if (std::memcmp(a + i, b + i, sizeof(float)) != 0 && !(std::isnan(a[i]) && std::isnan(b[i])))
      return false;
  return true;
}

template <typename M>
bool sameMatrix(const M& a, const M& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
  if constexpr (std::is_same_v<typename M::Scalar, float>)
    return sameFloats(a.data(), b.data(), static_cast<size_t>(a.size()));
  else
    return a == b;
}

}  // namespace

void expectSameMesh(const MeshWithAttributes& a, const MeshWithAttributes& b, const char* what) {
  if (!sameMatrix(a.mesh.vertices, b.mesh.vertices)) mismatch(what, "the vertices");
  if (!sameMatrix(a.mesh.triangles, b.mesh.triangles)) mismatch(what, "the triangles");
  if (!a.attributes != !b.attributes) mismatch(what, "whether there are attributes");
  if (!a.attributes) return;
  const SurfaceAttributes& x = *a.attributes;
  const SurfaceAttributes& y = *b.attributes;
  if (x.comments != y.comments) mismatch(what, "the comments");
  if (x.materialLibraries != y.materialLibraries) mismatch(what, "the mtllib names");
  if (x.statements.size() != y.statements.size()) mismatch(what, "the face statements");
  for (size_t i = 0; i < x.statements.size(); ++i)
    if (x.statements[i].kind != y.statements[i].kind ||
        x.statements[i].first != y.statements[i].first ||
        x.statements[i].value != y.statements[i].value)
      mismatch(what, "a face statement");
  if (!sameMatrix(x.texCoords, y.texCoords)) mismatch(what, "the texture coordinates");
  if (!sameMatrix(x.texCorners, y.texCorners)) mismatch(what, "the texture corners");
  if (!sameMatrix(x.normals, y.normals)) mismatch(what, "the normals");
  if (!sameMatrix(x.normalCorners, y.normalCorners)) mismatch(what, "the normal corners");
  if (x.colors.type != y.colors.type || !sameMatrix(x.colors.values, y.colors.values))
    mismatch(what, "the colours");
}

void expectSameText(const std::string& a, const std::string& b, const char* what) {
  if (a != b) mismatch(what, "the written bytes");
}

}  // namespace tvm::fuzz
