#include "pipeline/formats/ply_format.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>
#include <cstring>

#include "formats_test_helpers.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

using test::errorMessage;
using ::testing::HasSubstr;

std::string plyError(std::string_view bytes) {
  return errorMessage([&] { parsePly(bytes, "bad.ply"); });
}

// Appends a scalar in the requested byte order.
template <typename T>
void put(std::string& out, T value, bool bigEndian) {
  unsigned char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  if (bigEndian != (std::endian::native == std::endian::big))
    for (size_t i = 0; i < sizeof(T) / 2; ++i)
      std::swap(raw[i], raw[sizeof(T) - 1 - i]);
  out.append(reinterpret_cast<const char*>(raw), sizeof(T));
}

// A quad (two triangles after fanning) with extra properties and an extra element, in a
// binary encoding, with double x, int y, float z and a ushort/uint face list.
std::string binaryQuad(bool bigEndian) {
  std::string out = std::string("ply\nformat ") +
                    (bigEndian ? "binary_big_endian" : "binary_little_endian") +
                    " 1.0\ncomment made by hand\nelement vertex 4\nproperty double x\n"
                    "property uchar red\nproperty int y\nproperty float z\n"
                    "property list uchar float extra\n"
                    "element face 1\nproperty uchar flags\nproperty list ushort uint vertex_index\n"
                    "element edge 2\nproperty int a\nproperty int b\nend_header\n";
  const double xs[4] = {0.1, 1.0, 1.0, 0.0};
  const int32_t ys[4] = {0, 0, 1, 1};
  for (int i = 0; i < 4; ++i) {
    put<double>(out, xs[i], bigEndian);
    put<uint8_t>(out, 200, bigEndian);
    put<int32_t>(out, ys[i], bigEndian);
    put<float>(out, 0.5f * i, bigEndian);
    put<uint8_t>(out, 2, bigEndian);
    put<float>(out, 9.0f, bigEndian);
    put<float>(out, 8.0f, bigEndian);
  }
  put<uint8_t>(out, 7, bigEndian);
  put<uint16_t>(out, 4, bigEndian);
  for (uint32_t i : {0u, 1u, 2u, 3u})
    put<uint32_t>(out, i, bigEndian);
  for (int i = 0; i < 4; ++i)
    put<int32_t>(out, i, bigEndian);
  return out;
}

void expectQuad(const Mesh& mesh) {
  ASSERT_EQ(mesh.vertices.rows(), 4);
  ASSERT_EQ(mesh.triangles.rows(), 2);
  EXPECT_EQ(mesh.vertices(0, 0), static_cast<float>(0.1));
  EXPECT_EQ(mesh.vertices(2, 1), 1.0f);
  EXPECT_EQ(mesh.vertices(3, 2), 1.5f);
  EXPECT_EQ(mesh.triangles.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(mesh.triangles.row(1), Eigen::RowVector3i(0, 2, 3));
}

TEST(FormatsPly, BinaryLittleEndianWithMixedTypesAndSkippedData) {
  expectQuad(parsePly(binaryQuad(false), "q.ply"));
}

TEST(FormatsPly, BinaryBigEndian) {
  expectQuad(parsePly(binaryQuad(true), "q.ply"));
}

TEST(FormatsPly, AsciiWithCrlfHeaderAndOtherElements) {
  const std::string text =
      "ply\r\nformat ascii 1.0\r\ncomment x\r\nelement vertex 4\r\nproperty float x\r\n"
      "property float y\r\nproperty float z\r\nproperty uchar alpha\r\nelement material 1\r\n"
      "property list uchar int ids\r\nelement face 1\r\nproperty list uchar int vertex_indices\r\n"
      "end_header\r\n0.1 0 0 255\r\n1 0 0.5 255\r\n1 1 1 255\r\n0 1 1.5 255\r\n3 9 9 9\r\n"
      "4 0 1 2 3\r\n";
  expectQuad(parsePly(text, "q.ply"));
}

TEST(FormatsPly, RoundTripBinaryIsBitExact) {
  test::ScratchDir dir;
  const Mesh mesh = test::awkwardMesh(3);
  writePly(dir / "m.ply", mesh);
  const Mesh back = readPly(dir / "m.ply");
  EXPECT_TRUE(test::sameBits(mesh.vertices, back.vertices));
  EXPECT_EQ(mesh.triangles, back.triangles);
}

TEST(FormatsPly, RoundTripAsciiIsBitExact) {
  test::ScratchDir dir;
  const Mesh mesh = test::awkwardMesh(4);
  writePly(dir / "m.ply", mesh, PlyEncoding::Ascii);
  const Mesh back = readPly(dir / "m.ply");
  EXPECT_TRUE(test::sameBits(mesh.vertices, back.vertices));
  EXPECT_EQ(mesh.triangles, back.triangles);
}

TEST(FormatsPly, TruncatedBinaryNamesFileElementAndCount) {
  std::string bytes = binaryQuad(false);
  const size_t header = bytes.find("end_header\n") + 11;
  bytes.resize(header + 40);  // inside the second vertex
  const std::string msg = plyError(bytes);
  EXPECT_THAT(msg, HasSubstr("bad.ply"));
  EXPECT_THAT(msg, HasSubstr("truncated"));
  EXPECT_THAT(msg, HasSubstr("expected 4 'vertex' elements"));
}

TEST(FormatsPly, TruncatedBinaryInTheFaces) {
  std::string bytes = binaryQuad(false);
  bytes.resize(bytes.size() - 4 * 4 - 3 * 4);  // inside the face's index list
  const std::string msg = plyError(bytes);
  EXPECT_THAT(msg, HasSubstr("expected 1 'face' elements"));
}

TEST(FormatsPly, TruncatedAsciiNamesTheElement) {
  const std::string msg = plyError(
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n");
  EXPECT_THAT(msg, HasSubstr("bad.ply"));
  EXPECT_THAT(msg, HasSubstr("expected 3 'vertex' elements"));
}

TEST(FormatsPly, HugeCountInADamagedHeaderIsTruncationNotACrash) {
  const std::string msg = plyError(
      "ply\nformat binary_little_endian 1.0\nelement vertex 999999999999\nproperty float x\n"
      "property float y\nproperty float z\nend_header\nabc");
  EXPECT_THAT(msg, HasSubstr("truncated: expected 999999999999 'vertex' elements"));
}

TEST(FormatsPly, AsciiMalformedNumberNamesTheLine) {
  const std::string msg = plyError(
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 zz 0\n0 1 0\n3 0 1 2\n");
  EXPECT_THAT(msg, HasSubstr("bad.ply:11"));
  EXPECT_THAT(msg, HasSubstr("malformed number 'zz'"));
}

TEST(FormatsPly, AsciiWrongFieldCountNamesTheLine) {
  const std::string msg = plyError(
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0\n0 1 0\n3 0 1 2\n");
  EXPECT_THAT(msg, HasSubstr("bad.ply:11"));
  EXPECT_THAT(msg, HasSubstr("wrong field count"));
}

TEST(FormatsPly, IndexOutOfRangeNamesFaceAndLine) {
  const std::string msg = plyError(
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 3\n");
  EXPECT_THAT(msg, HasSubstr("bad.ply:14"));
  EXPECT_THAT(msg, HasSubstr("vertex index 3 of 'face' element 1 out of range (expected 0..2)"));
}

TEST(FormatsPly, NanCoordinateIsRejected) {
  const std::string msg = plyError(
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 nan\n0 1 0\n3 0 1 2\n");
  EXPECT_THAT(msg, HasSubstr("bad.ply:11"));
  EXPECT_THAT(msg, HasSubstr("coordinate z of 'vertex' element 1 is not finite"));
}

TEST(FormatsPly, MissingCoordinatePropertyIsNamed) {
  const std::string msg = plyError(
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n"
      "0 0\n");
  EXPECT_THAT(msg, HasSubstr("bad.ply"));
  EXPECT_THAT(msg, HasSubstr("no scalar property 'z'"));
}

TEST(FormatsPly, NotAPlyFile) {
  EXPECT_THAT(plyError("solid cube\n"), HasSubstr("expected 'ply' on the first line"));
}

TEST(FormatsPly, UnknownEncodingNamesTheHeaderLine) {
  const std::string msg = plyError("ply\nformat binary_middle_endian 1.0\nend_header\n");
  EXPECT_THAT(msg, HasSubstr("bad.ply:2"));
  EXPECT_THAT(msg, HasSubstr("unknown encoding"));
}

TEST(FormatsPly, NoFacesIsAnEmptyMesh) {
  const std::string msg = plyError(
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n0 0 0\n");
  EXPECT_THAT(msg, HasSubstr("empty mesh: no faces"));
}

}  // namespace
}  // namespace tvm
