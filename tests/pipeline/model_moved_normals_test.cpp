// Normals of moved vertices against closed forms: a plane tilted by a known angle, a plane
// folded along a hinge (moved vertices get the tilted half's normal, the hinge and the other
// half keep theirs bit for bit), a vertex between two perpendicular triangles of known areas
// (area weighting, not angle weighting), a flat-shaded roof whose split normals stay split,
// and normals that point against the winding.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>

#include "pipeline/model/moved_normals.h"
#include "support/textured_sequence.h"

namespace tvm {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The normal a corner has.
Eigen::Vector3f cornerNormal(const SurfaceAttributes& a, Eigen::Index t, int k) {
  return a.normals.row(a.normalCorners(t, k)).transpose();
}

bool sameBits(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  return std::memcmp(a.data(), b.data(), sizeof(float) * 3) == 0;
}

TEST(ModelMovedNormals, APlaneTiltedByAKnownAngle) {
  const Frame frame = test::makeTexturedSequence({.frames = 1}).frames[0];
  const double theta = 30.0 * kPi / 180.0;
  const Eigen::Matrix3f r = Eigen::AngleAxisf(float(theta), Eigen::Vector3f::UnitX()).matrix();
  // Turned about the x axis and lifted, so that no vertex stays where it was.
  const Points tilted =
      ((frame.vertices * r.transpose()).rowwise() + Eigen::RowVector3f(0, 0, 0.5f)).eval();
  const auto after = withMovedNormals(frame.surface, frame.vertices, tilted, frame.triangles);
  ASSERT_NE(after, frame.surface);
  // One normal per vertex before, one after: overwritten where they were.
  EXPECT_EQ(after->normals.rows(), frame.surface->normals.rows());
  EXPECT_EQ(after->normalCorners, frame.surface->normalCorners);
  const Eigen::Vector3f expected(0.0f, float(-std::sin(theta)), float(std::cos(theta)));
  for (Eigen::Index n = 0; n < after->normals.rows(); ++n)
    EXPECT_LT((after->normals.row(n).transpose() - expected).norm(), 1e-6f) << n;
  // Everything else is the frame's own.
  EXPECT_EQ(after->texCorners, frame.surface->texCorners);
  EXPECT_EQ(after->statements.size(), frame.surface->statements.size());
}

TEST(ModelMovedNormals, AFoldKeepsTheUnmovedCornersBitForBit) {
  // Vertices right of x = 0.5 turn about the hinge line (x = 0.5, along y) by θ; every
  // triangle around a moved vertex then lies in the turned half-plane.
  const Frame frame = test::makeTexturedSequence({.frames = 1}).frames[0];
  const double theta = 40.0 * kPi / 180.0;
  Points folded = frame.vertices;
  for (Eigen::Index v = 0; v < folded.rows(); ++v) {
    const double x = frame.vertices(v, 0) - 0.5;
    if (x <= 1e-6) continue;
    folded(v, 0) = float(0.5 + x * std::cos(theta));
    folded(v, 2) = float(-x * std::sin(theta));
  }
  const auto after = withMovedNormals(frame.surface, frame.vertices, folded, frame.triangles);
  const Eigen::Vector3f turned(float(std::sin(theta)), 0.0f, float(std::cos(theta)));
  int moved = 0, kept = 0;
  for (Eigen::Index t = 0; t < frame.triangles.rows(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int v = frame.triangles(t, k);
      if (frame.vertices(v, 0) - 0.5f > 1e-6f) {
        EXPECT_LT((cornerNormal(*after, t, k) - turned).norm(), 1e-6f) << "vertex " << v;
        ++moved;
      } else {
        EXPECT_TRUE(sameBits(cornerNormal(*after, t, k), cornerNormal(*frame.surface, t, k)));
        ++kept;
      }
    }
  EXPECT_GT(moved, 0);
  EXPECT_GT(kept, 0);
}

TEST(ModelMovedNormals, AreasWeighTheTrianglesNotTheirAngles) {
  // v between a triangle in z = 0 (legs L1 = 1, Y) and one in x = 0 (legs Y, L2 = 3), both
  // right-angled at v. v slides along y, the edge the two share: both keep their planes and
  // their areas keep the ratio 1 : 3, so the area-weighted normal is (3, 0, 1)/√10 (equal
  // angles would give (1, 0, 1)/√2).
  Points before(4, 3);
  before << 0, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0, 3;
  Triangles triangles(2, 3);
  triangles << 0, 1, 2, 0, 2, 3;
  auto a = std::make_shared<SurfaceAttributes>();
  a->normals = Points::Constant(4, 3, 0.5f);
  a->normalCorners = triangles;  // one normal per vertex
  Points after = before;
  after(0, 1) = 0.5f;
  const auto moved = withMovedNormals(a, before, after, triangles);
  const Eigen::Vector3f expected = Eigen::Vector3f(3, 0, 1) / std::sqrt(10.0f);
  EXPECT_LT((moved->normals.row(0).transpose() - expected).norm(), 1e-6f);
  for (int n = 1; n < 4; ++n)
    EXPECT_EQ(moved->normals.row(n), a->normals.row(n));
}

TEST(ModelMovedNormals, AFlatShadedRoofKeepsItsSplitNormals) {
  // Two faces meeting at the ridge x = 0; each face's corners share the face's normal, so the
  // ridge vertices have two. Turned rigidly, each face's corners get the turned face normal,
  // still one per face.
  Points before(6, 3);
  before << -1, 0, -1, 0, 0, 0, -1, 1, -1, 0, 1, 0, 1, 0, -1, 1, 1, -1;
  Triangles triangles(4, 3);
  triangles << 0, 1, 3, 0, 3, 2, 1, 4, 5, 1, 5, 3;
  auto a = std::make_shared<SurfaceAttributes>();
  a->normals.resize(2, 3);
  a->normals << -1, 0, 1, 1, 0, 1;
  a->normals.rowwise().normalize();
  a->normalCorners.resize(4, 3);
  a->normalCorners << 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1;
  const Eigen::Matrix3f r =
      Eigen::AngleAxisf(0.7f, Eigen::Vector3f(1, 2, 3).normalized()).toRotationMatrix();
  const Points after =
      ((before * r.transpose()).rowwise() + Eigen::RowVector3f(0.3f, -0.2f, 0.5f)).eval();
  const auto moved = withMovedNormals(a, before, after, triangles);
  EXPECT_EQ(moved->normals.rows(), 2);
  for (int t = 0; t < 4; ++t)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3f expected = r * a->normals.row(t < 2 ? 0 : 1).transpose();
      EXPECT_LT((cornerNormal(*moved, t, k) - expected).norm(), 2e-6f) << t << " " << k;
    }
  EXPECT_EQ(moved->normalCorners.col(0).head(2), Eigen::Vector2i(0, 0));
  EXPECT_EQ(moved->normalCorners.col(0).tail(2), Eigen::Vector2i(1, 1));
}

TEST(ModelMovedNormals, ANormalSharedWithUnmovedCornersStaysAndMovedOnesGetTheirOwn) {
  Points before(4, 3);
  before << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  Triangles triangles(2, 3);
  triangles << 0, 1, 2, 0, 2, 3;
  auto a = std::make_shared<SurfaceAttributes>();
  a->normals = Points(1, 3);
  a->normals << 0, 0, 1;
  a->normalCorners = Triangles::Zero(2, 3);
  a->normalCorners(1, 2) = -1;  // a corner without a normal stays without
  Points after = before;
  after(2, 2) = 1.0f;  // lift one corner of the square
  const auto moved = withMovedNormals(a, before, after, triangles);
  ASSERT_EQ(moved->normals.rows(), 2);
  EXPECT_EQ(moved->normals.row(0), a->normals.row(0));
  EXPECT_EQ(moved->normalCorners(0, 2), 1);
  EXPECT_EQ(moved->normalCorners(1, 1), 1);
  EXPECT_EQ(moved->normalCorners(1, 2), -1);
  EXPECT_EQ(moved->normalCorners(0, 0), 0);
  // Both triangles at vertex 2: (0,0,0) (1,0,0) (1,1,1) and (0,0,0) (1,1,1) (0,1,0).
  const Eigen::Vector3d n1 = Eigen::Vector3d(1, 0, 0).cross(Eigen::Vector3d(1, 1, 1));
  const Eigen::Vector3d n2 = Eigen::Vector3d(1, 1, 1).cross(Eigen::Vector3d(0, 1, 0));
  const Eigen::Vector3f expected = (n1 + n2).normalized().cast<float>();
  EXPECT_LT((moved->normals.row(1).transpose() - expected).norm(), 1e-6f);
}

TEST(ModelMovedNormals, NormalsAgainstTheWindingStayAgainstIt) {
  Frame frame = test::makeTexturedSequence({.frames = 1}).frames[0];
  auto flipped = std::make_shared<SurfaceAttributes>(*frame.surface);
  flipped->normals = -flipped->normals;
  const Points lifted =
      (frame.vertices.array().rowwise() + Eigen::Array3f(0, 0, 1).transpose()).matrix().eval();
  Points tilted = frame.vertices;
  tilted.col(2) = frame.vertices.col(0).array() + 0.5f;  // z = x + ½: tilted by 45° about y
  const auto moved = withMovedNormals(flipped, frame.vertices, tilted, frame.triangles);
  const Eigen::Vector3f expected = -Eigen::Vector3f(-1, 0, 1).normalized();
  for (Eigen::Index n = 0; n < moved->normals.rows(); ++n)
    EXPECT_LT((moved->normals.row(n).transpose() - expected).norm(), 1e-6f) << n;
  // A pure lift moves every vertex but no normal's direction.
  const auto liftedNormals = withMovedNormals(flipped, frame.vertices, lifted, frame.triangles);
  EXPECT_EQ(liftedNormals->normals.row(0), Eigen::RowVector3f(0, 0, -1));
}

TEST(ModelMovedNormals, NothingMovedOrNoNormalsIsTheSameAttributes) {
  const Frame frame = test::makeTexturedSequence({.frames = 1}).frames[0];
  EXPECT_EQ(withMovedNormals(frame.surface, frame.vertices, frame.vertices, frame.triangles),
            frame.surface);
  auto plain = std::make_shared<SurfaceAttributes>(*frame.surface);
  plain->normals.resize(0, 3);
  plain->normalCorners.resize(0, 3);
  const Points moved = (frame.vertices.array() + 1.0f).matrix();
  EXPECT_EQ(withMovedNormals(plain, frame.vertices, moved, frame.triangles), plain);
  EXPECT_EQ(withMovedNormals(nullptr, frame.vertices, moved, frame.triangles), nullptr);
}

TEST(ModelMovedNormals, TrianglesWithoutAreaKeepTheFilesNormal) {
  Points before(3, 3);
  before << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  Triangles triangles(1, 3);
  triangles << 0, 1, 2;
  auto a = std::make_shared<SurfaceAttributes>();
  a->normals = Points(3, 3);
  a->normals << 0, 0, 1, 0, 0, 1, 0.6f, 0, 0.8f;
  a->normalCorners = triangles;
  Points after = before;
  after.row(2) << 2, 0, 0;  // collinear now
  const auto moved = withMovedNormals(a, before, after, triangles);
  EXPECT_EQ(moved->normals.row(2), a->normals.row(2));
}

}  // namespace
}  // namespace tvm
