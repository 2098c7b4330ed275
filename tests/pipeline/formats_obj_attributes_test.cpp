// OBJ beyond geometry: a hand-written file whose every corner's texture and normal index is
// known (quads fanned with their corners, negative indices, each corner form), the
// statements between faces at their triangles, the header comments, mtllib and colours; the
// writer's text against a hand-written expectation; round trips byte for byte; and errors
// for every index and count that does not fit the data.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <tuple>

#include "formats_test_helpers.h"
#include "pipeline/formats/obj_format.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

using test::errorMessage;
using ::testing::HasSubstr;
using Kind = FaceStatement::Kind;

std::string objError(std::string_view text) {
  return errorMessage([&] { parseObjWithAttributes(text, "bad.obj"); });
}

constexpr const char* kHandWritten =
    "# made by hand\n"
    "#second line\n"
    "mtllib lib.mtl\n"
    "o thing\n"
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
    "vt 0 0\nvt 1 0\nvt 1 1 0.5\nvt 0 1\n"
    "vn 0 0 1\nvn 0 0 -1\n"
    "g front\nusemtl red\ns 1\n"
    "f 1/1/1 2/2/1 3/3/1 4/4/1\n"
    "# a comment after the header is not kept\n"
    "g back\nusemtl blue\ns off\n"
    "f -1//-1 -2//2 -3//2\n"
    "f 1/4 3/2 2/1\n"
    "f 2 3 4\n"
    "g\n";

Triangles rows(std::initializer_list<std::array<int32_t, 3>> list) {
  Triangles t(static_cast<Eigen::Index>(list.size()), 3);
  Eigen::Index i = 0;
  for (const auto& r : list)
    t.row(i++) << r[0], r[1], r[2];
  return t;
}

TEST(FormatsObjAttributes, EveryCornerKeepsItsOwnTextureAndNormalIndex) {
  const MeshWithAttributes m = parseObjWithAttributes(kHandWritten, "hand.obj");
  ASSERT_TRUE(m.attributes);
  const SurfaceAttributes& a = *m.attributes;
  // The quad fans into (1 2 3) (1 3 4) with its corners' vt and vn; -1//-1 is the last vertex
  // and the last normal; v/t has no normal; a bare face has neither.
  EXPECT_EQ(m.mesh.triangles, rows({{0, 1, 2}, {0, 2, 3}, {3, 2, 1}, {0, 2, 1}, {1, 2, 3}}));
  EXPECT_EQ(a.texCorners, rows({{0, 1, 2}, {0, 2, 3}, {-1, -1, -1}, {3, 1, 0}, {-1, -1, -1}}));
  EXPECT_EQ(a.normalCorners, rows({{0, 0, 0}, {0, 0, 0}, {1, 1, 1}, {-1, -1, -1}, {-1, -1, -1}}));
  // Three components because one coordinate has a w; the others' w is 0.
  ASSERT_EQ(a.texCoords.rows(), 4);
  ASSERT_EQ(a.texCoords.cols(), 3);
  EXPECT_EQ(a.texCoords.row(2), Eigen::RowVector3f(1, 1, 0.5f));
  EXPECT_EQ(a.texCoords.row(3), Eigen::RowVector3f(0, 1, 0));
  ASSERT_EQ(a.normals.rows(), 2);
  EXPECT_EQ(a.normals.row(1), Eigen::RowVector3f(0, 0, -1));
  EXPECT_THAT(a.comments, ::testing::ElementsAre(" made by hand", "second line"));
  EXPECT_THAT(a.materialLibraries, ::testing::ElementsAre("lib.mtl"));
  ASSERT_EQ(a.statements.size(), 8u);
  const std::vector<std::tuple<Kind, int32_t, std::string>> expected = {
      {Kind::Object, 0, "thing"},  {Kind::Group, 0, "front"}, {Kind::Material, 0, "red"},
      {Kind::Smoothing, 0, "1"},   {Kind::Group, 2, "back"},  {Kind::Material, 2, "blue"},
      {Kind::Smoothing, 2, "off"}, {Kind::Group, 5, ""}};
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(a.statements[i].kind, std::get<0>(expected[i])) << i;
    EXPECT_EQ(a.statements[i].first, std::get<1>(expected[i])) << i;
    EXPECT_EQ(a.statements[i].value, std::get<2>(expected[i])) << i;
  }
  const std::vector<TriangleRange> materials = a.ranges(Kind::Material, 5);
  ASSERT_EQ(materials.size(), 2u);
  EXPECT_EQ(materials[0].first, 0);
  EXPECT_EQ(materials[0].end, 2);
  EXPECT_EQ(materials[0].name, "red");
  EXPECT_EQ(materials[1].first, 2);
  EXPECT_EQ(materials[1].end, 5);
  EXPECT_EQ(materials[1].name, "blue");
  EXPECT_FALSE(a.hasColors());
  EXPECT_NO_THROW(a.check(4, 5, "hand.obj"));
}

TEST(FormatsObjAttributes, TheWriterPutsEveryStatementBackWhereItWas) {
  const MeshWithAttributes m = parseObjWithAttributes(kHandWritten, "hand.obj");
  const std::string written = formatObj(m.mesh.vertices, m.mesh.triangles, m.attributes.get());
  EXPECT_EQ(written,
            "# made by hand\n#second line\nmtllib lib.mtl\n"
            "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
            "vt 0 0 0\nvt 1 0 0\nvt 1 1 0.5\nvt 0 1 0\n"
            "vn 0 0 1\nvn 0 0 -1\n"
            "o thing\ng front\nusemtl red\ns 1\n"
            "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n"
            "g back\nusemtl blue\ns off\n"
            "f 4//2 3//2 2//2\nf 1/4 3/2 2/1\nf 2 3 4\n"
            "g\n");
}

TEST(FormatsObjAttributes, RoundTripsKeepEveryBitAndByte) {
  // Awkward floats in positions, texture coordinates, normals and colours.
  const Mesh mesh = test::awkwardMesh(7);
  SurfaceAttributes a;
  a.comments = {" exported", ""};
  a.materialLibraries = {"a b.mtl"};
  a.texCoords = TexCoords(3, 2);
  a.texCoords << 0.1f, 1.0e-38f, -0.0f, 0.3333333f, 1.0f, 1.0e-45f;
  a.texCorners = Triangles::Constant(mesh.triangles.rows(), 3, 2);
  a.texCorners.row(3) << 0, 1, -1;
  a.normals = test::awkwardMesh(8).vertices;  // finite, awkward bits
  a.normalCorners = mesh.triangles;
  a.colors.type = VertexColors::Type::Float32;
  a.colors.values = Eigen::MatrixXf::Constant(mesh.vertices.rows(), 4, 0.7f);
  a.colors.values(2, 1) = 0.123456789f;
  a.statements = {{Kind::Material, 0, "m 1"}, {Kind::Group, 3, "g"}, {Kind::Object, 8, "end"}};
  const std::string text = formatObj(mesh.vertices, mesh.triangles, &a);
  const MeshWithAttributes back = parseObjWithAttributes(text, "round.obj");
  ASSERT_TRUE(back.attributes);
  EXPECT_TRUE(test::sameBits(back.mesh.vertices, mesh.vertices));
  EXPECT_EQ(back.mesh.triangles, mesh.triangles);
  const SurfaceAttributes& b = *back.attributes;
  EXPECT_EQ(b.texCoords.cols(), 2);
  EXPECT_EQ(0, std::memcmp(b.texCoords.data(), a.texCoords.data(), 6 * sizeof(float)));
  EXPECT_EQ(b.texCorners, a.texCorners);
  EXPECT_TRUE(test::sameBits(b.normals, a.normals));
  EXPECT_EQ(b.normalCorners, a.normalCorners);
  ASSERT_EQ(b.colors.values.cols(), 4);
  EXPECT_EQ(0, std::memcmp(b.colors.values.data(), a.colors.values.data(),
                           sizeof(float) * a.colors.values.size()));
  EXPECT_EQ(b.comments, a.comments);
  EXPECT_EQ(b.materialLibraries, a.materialLibraries);
  ASSERT_EQ(b.statements.size(), 3u);
  EXPECT_EQ(b.statements[1].first, 3);
  EXPECT_EQ(b.statements[2].first, 8);
  EXPECT_EQ(b.statements[2].value, "end");
  EXPECT_EQ(formatObj(back.mesh.vertices, back.mesh.triangles, &b), text);
}

TEST(FormatsObjAttributes, GeometryOnlyFilesHaveNoAttributes) {
  const MeshWithAttributes m =
      parseObjWithAttributes("v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 3\nl 1 2\n", "t.obj");
  EXPECT_FALSE(m.attributes);
  test::ScratchDir dir;
  test::writeText(dir / "c.obj", "# only a comment\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const MeshWithAttributes c = readObjWithAttributes(dir / "c.obj");
  ASSERT_TRUE(c.attributes);
  EXPECT_EQ(c.attributes->sourceFolder, std::filesystem::absolute(dir.path()));
  EXPECT_EQ(formatObj(c.mesh.vertices, c.mesh.triangles, c.attributes.get()),
            "# only a comment\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
}

TEST(FormatsObjAttributes, VertexColoursAndTheVerticesWithout) {
  const MeshWithAttributes m = parseObjWithAttributes(
      "v 0 0 0 1 0 0\nv 1 0 0\nv 0 1 0 0 0 1 0.5\nv 0 0 1 2 2\nf 1 2 3\n", "c.obj");
  ASSERT_TRUE(m.attributes);
  const VertexColors& c = m.attributes->colors;
  EXPECT_EQ(c.type, VertexColors::Type::Float32);
  ASSERT_EQ(c.values.rows(), 4);
  ASSERT_EQ(c.values.cols(), 4);  // one vertex has an alpha
  EXPECT_EQ(c.values.row(0), Eigen::RowVector4f(1, 0, 0, 1));
  EXPECT_EQ(c.values.row(1), Eigen::RowVector4f(1, 1, 1, 1));  // none given: white
  EXPECT_EQ(c.values.row(2), Eigen::RowVector4f(0, 0, 1, 0.5f));
  EXPECT_EQ(c.values.row(3), Eigen::RowVector4f(1, 1, 1, 1));  // x y z w w: not a colour
  EXPECT_EQ(c.byte(2, 3), 128);
  EXPECT_EQ(c.byte(0, 0), 255);
}

TEST(FormatsObjAttributes, AFaceThatTurnsOutToHaveCornerIndicesKeepsThemAll) {
  // Plain faces are read on a fast path until a corner has more than a vertex index; a face
  // that starts plain and gets one later is read again whole.
  const MeshWithAttributes m = parseObjWithAttributes(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvn 0 0 1\nf 1 2 3\nf 2 4 3/1 1//1\nf 1 2 3\n",
      "m.obj");
  EXPECT_EQ(m.mesh.triangles, rows({{0, 1, 2}, {1, 3, 2}, {1, 2, 0}, {0, 1, 2}}));
  EXPECT_EQ(m.attributes->texCorners, rows({{-1, -1, -1}, {-1, -1, 0}, {-1, 0, -1}, {-1, -1, -1}}));
  EXPECT_EQ(m.attributes->normalCorners,
            rows({{-1, -1, -1}, {-1, -1, -1}, {-1, -1, 0}, {-1, -1, -1}}));
}

TEST(FormatsObjAttributes, TextureAndNormalIndicesMayComeBeforeTheirData) {
  const MeshWithAttributes m =
      parseObjWithAttributes("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/2 2/2 3/1\nvt 0 0\nvt 1 1\n", "f.obj");
  EXPECT_EQ(m.attributes->texCorners, rows({{1, 1, 0}}));
}

TEST(FormatsObjAttributes, TextureIndexBeyondTheFileNamesLineAndCount) {
  const std::string msg = objError("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/5 3/1\nvt 1 1\n");
  EXPECT_THAT(msg, HasSubstr("bad.obj:5"));
  EXPECT_THAT(msg, HasSubstr("texture coordinate index 5 out of range"));
  EXPECT_THAT(msg, HasSubstr("expected 1..2: the file has 2 texture coordinates"));
  EXPECT_THAT(msg, HasSubstr("'f 1/1 2/5 3/1'"));
}

TEST(FormatsObjAttributes, NegativeNormalIndexBeyondTheNormalsSoFar) {
  const std::string msg = objError("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvn 0 1 0\nf 1//-3 2 3\n");
  EXPECT_THAT(msg, HasSubstr("bad.obj:6"));
  EXPECT_THAT(msg, HasSubstr("normal index -3 out of range (expected -1..-2"));
}

TEST(FormatsObjAttributes, ZeroAndHugeCornerIndicesAreOutOfRange) {
  EXPECT_THAT(objError("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/0 2/1 3/1\n"),
              HasSubstr("bad.obj:5: texture coordinate index 0"));
  EXPECT_THAT(objError("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//99999999999999999999 2 3\n"),
              HasSubstr("normal index 99999999999999999999 out of range (expected at most"));
  EXPECT_THAT(objError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/x 2 3\n"),
              HasSubstr("malformed face index '1/x'"));
}

TEST(FormatsObjAttributes, WrongCountsAndNonFiniteValues) {
  EXPECT_THAT(objError("vt 0 0 0 0\n"),
              HasSubstr("bad.obj:1: wrong field count: 4 numbers after 'vt' (expected u, u v"));
  EXPECT_THAT(objError("v 0 0 0\nvt\n"), HasSubstr("bad.obj:2: wrong field count: 0 numbers"));
  EXPECT_THAT(objError("vn 0 1\n"),
              HasSubstr("wrong field count: 2 numbers after 'vn' (expected x y z)"));
  EXPECT_THAT(objError("vt nan 0\n"), HasSubstr("texture coordinate u is not finite"));
  EXPECT_THAT(objError("vn 0 inf 0\n"), HasSubstr("normal y is not finite"));
  EXPECT_THAT(objError("v 0 0 0 1 0 nan\n"), HasSubstr("colour b is not finite"));
  EXPECT_THAT(objError("v 0 0 0\nvt 0 0x\n"), HasSubstr("bad.obj:2: malformed number '0x'"));
}

TEST(FormatsObjAttributes, StatementValuesLoseSurroundingBlanksAndTrailingComments) {
  const MeshWithAttributes m = parseObjWithAttributes(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl   skin tone#2   # note\r\ng\tarm left \r\n"
      "mtllib  a.mtl  \nf 1 2 3\n",
      "s.obj");
  ASSERT_EQ(m.attributes->statements.size(), 2u);
  EXPECT_EQ(m.attributes->statements[0].value, "skin tone#2");
  EXPECT_EQ(m.attributes->statements[1].value, "arm left");
  EXPECT_THAT(m.attributes->materialLibraries, ::testing::ElementsAre("a.mtl"));
  EXPECT_TRUE(m.attributes->comments.empty());
}

}  // namespace
}  // namespace tvm
