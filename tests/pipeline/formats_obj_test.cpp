#include "pipeline/formats/obj_format.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "formats_test_helpers.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

using test::errorMessage;
using ::testing::HasSubstr;

std::string objError(std::string_view text) {
  return errorMessage([&] { parseObj(text, "bad.obj"); });
}

TEST(FormatsObj, ParsesVerticesAndFaces) {
  const Mesh mesh = parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "t.obj");
  ASSERT_EQ(mesh.vertices.rows(), 3);
  ASSERT_EQ(mesh.triangles.rows(), 1);
  EXPECT_EQ(mesh.vertices(1, 0), 1.0f);
  EXPECT_EQ(mesh.triangles.row(0), Eigen::RowVector3i(0, 1, 2));
}

TEST(FormatsObj, AllCornerFormsAndNegativeIndices) {
  const Mesh mesh = parseObj(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvn 0 0 1\n"
      "f 1/1 2/1 3/1\nf 2//1 4//1 3//1\nf 1/1/1 2/1/1 4/1/1\nf -4 -3 -1\n",
      "t.obj");
  ASSERT_EQ(mesh.triangles.rows(), 4);
  EXPECT_EQ(mesh.triangles.row(1), Eigen::RowVector3i(1, 3, 2));
  EXPECT_EQ(mesh.triangles.row(3), Eigen::RowVector3i(0, 1, 3));
}

TEST(FormatsObj, NegativeIndicesAreRelativeToTheVerticesSoFar) {
  const Mesh mesh =
      parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 5 5 5\nf -1 -2 -3\n", "t.obj");
  EXPECT_EQ(mesh.triangles.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(mesh.triangles.row(1), Eigen::RowVector3i(3, 2, 1));
}

TEST(FormatsObj, PolygonsAreFanTriangulated) {
  const Mesh mesh =
      parseObj("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv -1 1 0\nf 1 2 3 4 5\n", "t.obj");
  ASSERT_EQ(mesh.triangles.rows(), 3);
  EXPECT_EQ(mesh.triangles.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(mesh.triangles.row(1), Eigen::RowVector3i(0, 2, 3));
  EXPECT_EQ(mesh.triangles.row(2), Eigen::RowVector3i(0, 3, 4));
}

TEST(FormatsObj, CommentsCrlfBlankLinesAndOtherStatementsAreIgnored) {
  const Mesh mesh = parseObj(
      "# header\r\n\r\nmtllib a.mtl\r\no thing\r\ng group\r\ns off\r\nusemtl m\r\n"
      "v 0 0 0 # trailing comment\r\n  v\t1 0 0\r\nv 0 1 0 1\r\nv 0 0 1 0.5 0.5 0.5\r\n"
      "vn 0 0 1\r\nvt 0 0\r\nl 1 2\r\nvp 0.5\r\n   \r\nf 1 2 3\r\nf 1 3 4",
      "t.obj");
  EXPECT_EQ(mesh.vertices.rows(), 4);
  EXPECT_EQ(mesh.triangles.rows(), 2);
  EXPECT_EQ(mesh.vertices(1, 0), 1.0f);
}

TEST(FormatsObj, DegenerateAndNonManifoldAreNotErrors) {
  // A zero-area triangle, a repeated corner and an edge shared by three faces: the parser
  // reads geometry and leaves judging it to the topology code.
  const Mesh mesh = parseObj(
      "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\n"
      "f 1 2 3\nf 1 1 2\nf 1 2 4\nf 1 2 5\nf 1 2 6\n",
      "t.obj");
  EXPECT_EQ(mesh.triangles.rows(), 5);
}

TEST(FormatsObj, RoundTripIsBitExact) {
  test::ScratchDir dir;
  const Mesh mesh = test::awkwardMesh();
  writeObj(dir / "m.obj", mesh);
  const Mesh back = readObj(dir / "m.obj");
  EXPECT_TRUE(test::sameBits(mesh.vertices, back.vertices));
  EXPECT_EQ(mesh.triangles, back.triangles);
}

TEST(FormatsObj, MalformedNumberNamesFileLineAndText) {
  const std::string msg = objError("v 0 0 0\nv 1 abc 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_THAT(msg, HasSubstr("bad.obj:2"));
  EXPECT_THAT(msg, HasSubstr("malformed number 'abc'"));
  EXPECT_THAT(msg, HasSubstr("'v 1 abc 0'"));
  EXPECT_THAT(msg, HasSubstr("expected a decimal number"));
}

TEST(FormatsObj, NumberWithTrailingGarbageIsMalformed) {
  const std::string msg = objError("v 0 0 0\nv 1 0 0\nv 0 1.5x 0\nf 1 2 3\n");
  EXPECT_THAT(msg, HasSubstr("bad.obj:3"));
  EXPECT_THAT(msg, HasSubstr("'1.5x'"));
}

TEST(FormatsObj, TooFewCoordinatesIsAWrongFieldCount) {
  const std::string msg = objError("v 0 0 0\nv 1 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_THAT(msg, HasSubstr("bad.obj:2"));
  EXPECT_THAT(msg, HasSubstr("wrong field count"));
  EXPECT_THAT(msg, HasSubstr("expected x y z"));
}

TEST(FormatsObj, TooManyCoordinatesIsAWrongFieldCount) {
  const std::string msg = objError("v 0 0 0 1 2 3 4 5\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_THAT(msg, HasSubstr("bad.obj:1"));
  EXPECT_THAT(msg, HasSubstr("wrong field count: 8 numbers"));
}

TEST(FormatsObj, FaceWithTwoCornersIsAWrongFieldCount) {
  const std::string msg = objError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2\n");
  EXPECT_THAT(msg, HasSubstr("bad.obj:5"));
  EXPECT_THAT(msg, HasSubstr("2 corners"));
  EXPECT_THAT(msg, HasSubstr("expected at least 3"));
}

TEST(FormatsObj, MalformedFaceIndex) {
  const std::string msg = objError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x3\n");
  EXPECT_THAT(msg, HasSubstr("bad.obj:4"));
  EXPECT_THAT(msg, HasSubstr("malformed face index 'x3'"));
}

TEST(FormatsObj, FaceIndexZeroIsOutOfRange) {
  const std::string msg = objError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
  EXPECT_THAT(msg, HasSubstr("bad.obj:4"));
  EXPECT_THAT(msg, HasSubstr("face index 0"));
  EXPECT_THAT(msg, HasSubstr("'f 0 1 2'"));
}

TEST(FormatsObj, PositiveFaceIndexBeyondVertexCount) {
  const std::string msg =
      objError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 4\nv 1 1 1\nf 1 2 9\n");
  // Index 4 exists once the last vertex is read; 9 never does.
  EXPECT_THAT(msg, HasSubstr("bad.obj:7"));
  EXPECT_THAT(msg, HasSubstr("face index 9 out of range"));
  EXPECT_THAT(msg, HasSubstr("expected 1..4"));
  EXPECT_THAT(msg, HasSubstr("'f 1 2 9'"));
}

TEST(FormatsObj, NegativeFaceIndexBeyondVerticesSoFar) {
  const std::string msg = objError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\nv 1 1 1\n");
  EXPECT_THAT(msg, HasSubstr("bad.obj:4"));
  EXPECT_THAT(msg, HasSubstr("face index -4 out of range"));
  EXPECT_THAT(msg, HasSubstr("expected -1..-3"));
}

TEST(FormatsObj, NanCoordinateIsRejected) {
  const std::string msg = objError("v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_THAT(msg, HasSubstr("bad.obj:2"));
  EXPECT_THAT(msg, HasSubstr("coordinate y is not finite"));
}

TEST(FormatsObj, InfiniteCoordinateIsRejected) {
  EXPECT_THAT(objError("v 0 0 0\nv 1 0 0\nv inf 1 0\nf 1 2 3\n"), HasSubstr("bad.obj:3"));
  // Beyond float range counts as infinite too.
  const std::string msg = objError("v 0 0 0\nv 1 0 0\nv 0 1 1e39\nf 1 2 3\n");
  EXPECT_THAT(msg, HasSubstr("bad.obj:3"));
  EXPECT_THAT(msg, HasSubstr("coordinate z is not finite"));
}

TEST(FormatsObj, TinyValuesUnderflowQuietly) {
  const Mesh mesh = parseObj("v 1e-50 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "t.obj");
  EXPECT_EQ(mesh.vertices(0, 0), 0.0f);
}

TEST(FormatsObj, NoTrianglesIsAnEmptyMesh) {
  const std::string msg = objError("v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  EXPECT_THAT(msg, HasSubstr("bad.obj"));
  EXPECT_THAT(msg, HasSubstr("empty mesh: no faces"));
}

TEST(FormatsObj, NoVerticesIsAnEmptyMesh) {
  const std::string msg = objError("# nothing here\n");
  EXPECT_THAT(msg, HasSubstr("bad.obj"));
  EXPECT_THAT(msg, HasSubstr("empty mesh: no vertices"));
}

TEST(FormatsObj, MissingFileNamesTheFile) {
  test::ScratchDir dir;
  const std::string msg = errorMessage([&] { readObj(dir / "missing.obj"); });
  EXPECT_THAT(msg, HasSubstr("missing.obj"));
  EXPECT_THAT(msg, HasSubstr("cannot open"));
}

TEST(FormatsObj, ReadObjNamesThePathInErrors) {
  test::ScratchDir dir;
  test::writeText(dir / "broken.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
  const std::string msg = errorMessage([&] { readObj(dir / "broken.obj"); });
  EXPECT_THAT(msg, HasSubstr((dir / "broken.obj").string() + ":4"));
}

}  // namespace
}  // namespace tvm
