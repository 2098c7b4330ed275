#pragma once
// Small helpers shared by the formats tests.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <string_view>

#include "pipeline/model/error.h"
#include "pipeline/model/geometry.h"

namespace tvm::test {

// The message of the tvm::Error that `f` throws (a test failure when it throws none).
template <typename F>
std::string errorMessage(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a tvm::Error";
  return {};
}

inline void writeText(const std::filesystem::path& file, std::string_view text) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

// A closed octahedron with awkward floats (many significant digits, tiny and large values)
// so that round trips prove bit-exactness rather than a few printed digits.
inline Mesh awkwardMesh(unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> jitter(-1.0f, 1.0f);
  Mesh mesh;
  mesh.vertices.resize(6, 3);
  mesh.vertices << 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1;
  for (Eigen::Index i = 0; i < mesh.vertices.size(); ++i)
    mesh.vertices.data()[i] += jitter(rng) * 0.1234567f;
  mesh.vertices(0, 1) = 1.0e-38f;  // near the smallest normal float
  mesh.vertices(1, 2) = -3.4e38f;  // near the largest
  mesh.vertices(2, 0) = 0.1f;      // not representable in binary
  mesh.vertices(3, 0) = -0.0f;
  mesh.vertices(4, 1) = 1.0e-45f;  // a denormal
  mesh.triangles.resize(8, 3);
  mesh.triangles << 0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5;
  return mesh;
}

// Bit-exact comparison (memcmp-like, so -0 differs from +0 and NaN patterns count).
inline bool sameBits(const Points& a, const Points& b) {
  return a.rows() == b.rows() &&
         (a.size() == 0 || std::memcmp(a.data(), b.data(), sizeof(float) * a.size()) == 0);
}

}  // namespace tvm::test
