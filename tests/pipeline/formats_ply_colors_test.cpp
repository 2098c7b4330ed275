// PLY per-vertex colours and comments: uchar rgba in ascii, float rgb in big-endian binary
// between properties that are skipped, MeshLab's diffuse_* names, colours of mixed types not
// taken as colours; round trips of both encodings value for value and byte for byte, and the
// writer's header against a hand-written one.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>
#include <cstring>

#include "formats_test_helpers.h"
#include "pipeline/formats/ply_format.h"

namespace tvm {
namespace {

template <typename T>
void put(std::string& out, T value, bool bigEndian) {
  unsigned char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  if (bigEndian != (std::endian::native == std::endian::big))
    for (size_t i = 0; i < sizeof(T) / 2; ++i)
      std::swap(raw[i], raw[sizeof(T) - 1 - i]);
  out.append(reinterpret_cast<const char*>(raw), sizeof(T));
}

constexpr const char* kAsciiRgba =
    "ply\nformat ascii 1.0\ncomment scanned by hand\ncomment  two  blanks\n"
    "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n"
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
    "0 0 0 255 0 0 255\n1 0 0 0 255 0 128\n0 1 0 0 0 255 0\n3 0 1 2\n";

TEST(FormatsPlyColors, AsciiUcharRgbaAndTheComments) {
  const MeshWithAttributes m = parsePlyWithAttributes(kAsciiRgba, "c.ply");
  ASSERT_TRUE(m.attributes);
  const VertexColors& c = m.attributes->colors;
  EXPECT_EQ(c.type, VertexColors::Type::UInt8);
  ASSERT_EQ(c.values.rows(), 3);
  ASSERT_EQ(c.values.cols(), 4);
  EXPECT_EQ(c.values.row(0), Eigen::RowVector4f(255, 0, 0, 255));
  EXPECT_EQ(c.values.row(1), Eigen::RowVector4f(0, 255, 0, 128));
  EXPECT_EQ(c.byte(2, 2), 255);
  EXPECT_THAT(m.attributes->comments, ::testing::ElementsAre("scanned by hand", " two  blanks"));
  // Written back as read, in either encoding.
  EXPECT_EQ(formatPly(m.mesh.vertices, m.mesh.triangles, PlyEncoding::Ascii, m.attributes.get()),
            "ply\nformat ascii 1.0\ncomment scanned by hand\ncomment  two  blanks\n"
            "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
            "property uchar red\nproperty uchar green\nproperty uchar blue\n"
            "property uchar alpha\nelement face 1\nproperty list uchar int vertex_indices\n"
            "end_header\n0 0 0 255 0 0 255\n1 0 0 0 255 0 128\n0 1 0 0 0 255 0\n3 0 1 2\n");
}

// Double x, float rgb among a skipped uchar and a skipped list, big-endian.
std::string binaryFloatRgb() {
  std::string out =
      "ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty double x\n"
      "property float y\nproperty float z\nproperty float red\nproperty uchar quality\n"
      "property float green\nproperty list uchar int extra\nproperty double blue\n"
      "element face 1\nproperty list uchar uint vertex_indices\nend_header\n";
  const float colours[3][3] = {{0.1f, 0.2f, 0.3f}, {1.0f, 0.5f, 1.0e-38f}, {0.0f, -0.0f, 1.0f}};
  for (int i = 0; i < 3; ++i) {
    put<double>(out, i, true);
    put<float>(out, i == 2, true);
    put<float>(out, 0.0f, true);
    put<float>(out, colours[i][0], true);
    put<uint8_t>(out, 9, true);
    put<float>(out, colours[i][1], true);
    put<uint8_t>(out, 1, true);
    put<int32_t>(out, 7, true);
    put<double>(out, colours[i][2], true);
  }
  put<uint8_t>(out, 3, true);
  for (uint32_t i : {0u, 1u, 2u})
    put<uint32_t>(out, i, true);
  return out;
}

TEST(FormatsPlyColors, BinaryFloatColoursBetweenOtherProperties) {
  const MeshWithAttributes m = parsePlyWithAttributes(binaryFloatRgb(), "f.ply");
  ASSERT_TRUE(m.attributes);
  const VertexColors& c = m.attributes->colors;
  EXPECT_EQ(c.type, VertexColors::Type::Float32);
  ASSERT_EQ(c.values.cols(), 3);
  EXPECT_EQ(c.values(0, 0), 0.1f);
  EXPECT_EQ(c.values(1, 2), 1.0e-38f);
  EXPECT_TRUE(std::signbit(c.values(2, 1)));
  EXPECT_EQ(m.mesh.vertices(2, 1), 1.0f);
  EXPECT_TRUE(m.attributes->comments.empty());
}

TEST(FormatsPlyColors, DiffuseNamesAreColoursMixedTypesAreNot) {
  const std::string diffuse =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nproperty uchar diffuse_red\nproperty uchar diffuse_green\n"
      "property uchar diffuse_blue\nelement face 1\nproperty list uchar int vertex_indices\n"
      "end_header\n0 0 0 1 2 3\n1 0 0 4 5 6\n0 1 0 7 8 300\n3 0 1 2\n";
  const MeshWithAttributes d = parsePlyWithAttributes(diffuse, "d.ply");
  ASSERT_TRUE(d.attributes);
  EXPECT_EQ(d.attributes->colors.values.row(2), Eigen::RowVector3f(7, 8, 255));  // clamped
  std::string mixed = diffuse;
  mixed.replace(mixed.find("uchar diffuse_green"), 19, "float diffuse_green");
  EXPECT_FALSE(parsePlyWithAttributes(mixed, "m.ply").attributes);
}

TEST(FormatsPlyColors, RoundTripsOfBothEncodingsKeepEveryBitAndByte) {
  const Mesh mesh = test::awkwardMesh(5);
  for (const auto type : {VertexColors::Type::UInt8, VertexColors::Type::Float32}) {
    SurfaceAttributes a;
    a.colors.type = type;
    a.colors.values =
        Eigen::MatrixXf::Zero(mesh.vertices.rows(), type == VertexColors::Type::UInt8 ? 4 : 3);
    for (Eigen::Index i = 0; i < a.colors.values.size(); ++i)
      a.colors.values.data()[i] =
          type == VertexColors::Type::UInt8 ? float((i * 37) % 256) : 1.0f / float(i + 3);
    for (const auto encoding : {PlyEncoding::Ascii, PlyEncoding::BinaryLittleEndian}) {
      const std::string bytes = formatPly(mesh.vertices, mesh.triangles, encoding, &a);
      const MeshWithAttributes back = parsePlyWithAttributes(bytes, "r.ply");
      ASSERT_TRUE(back.attributes);
      EXPECT_TRUE(test::sameBits(back.mesh.vertices, mesh.vertices));
      EXPECT_EQ(back.mesh.triangles, mesh.triangles);
      EXPECT_EQ(back.attributes->colors.type, type);
      ASSERT_EQ(back.attributes->colors.values.cols(), a.colors.values.cols());
      EXPECT_EQ(0, std::memcmp(back.attributes->colors.values.data(), a.colors.values.data(),
                               sizeof(float) * a.colors.values.size()));
      // The default comment came back as the file's own: the next write is the same bytes.
      EXPECT_THAT(back.attributes->comments, ::testing::ElementsAre("written by TVM Studio"));
      EXPECT_EQ(formatPly(back.mesh.vertices, back.mesh.triangles, encoding, back.attributes.get()),
                bytes);
    }
  }
}

TEST(FormatsPlyColors, AFileWithoutColoursOrCommentsHasNoAttributes) {
  const std::string plain =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nproperty uchar red\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n0 0 0 1\n1 0 0 1\n0 1 0 1\n3 0 1 2\n";
  EXPECT_FALSE(parsePlyWithAttributes(plain, "p.ply").attributes);
}

}  // namespace
}  // namespace tvm
