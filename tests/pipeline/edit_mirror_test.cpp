// Symmetry (issue 16 item 5) on the humanoid's idle clip, which is symmetric about x = 0:
// the plane found from frame 0's centers is that plane, a mirrored edit leaves a symmetric
// surface (each moved vertex's reflection lies on the edited surface, by brute force over
// its triangles), and it is one undo step.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "edit_humanoid_helpers.h"
#include "edit_test_helpers.h"
#include "pipeline/edit/edit_document.h"
#include "pipeline/edit/edit_log.h"
#include "pipeline/edit/mirror_plane.h"
#include "pipeline/edit/mirror_stroke.h"

namespace tvm {
namespace {

using test::humanoid;

// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection 5.1.5).
Eigen::Vector3d closestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                  const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

double distanceToSurface(const Eigen::Vector3d& p, const Points& v, const Triangles& t) {
  double best = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < t.rows(); ++i) {
    const Eigen::Vector3d a = v.row(t(i, 0)).transpose().cast<double>();
    if ((a - p).norm() > best + 0.1) continue;  // the humanoid's triangles are < 0.1 across
    const Eigen::Vector3d q = closestOnTriangle(p, a, v.row(t(i, 1)).transpose().cast<double>(),
                                                v.row(t(i, 2)).transpose().cast<double>());
    best = std::min(best, (q - p).norm());
  }
  return best;
}

// Mean distance from the reflections of the vertices `moved` to the surface (v, t).
double mirrorDistance(const Points& v, const Triangles& t, const std::vector<int>& moved,
                      const MirrorPlane& plane) {
  double sum = 0;
  for (int i : moved)
    sum += distanceToSurface(plane.reflect(v.row(i).transpose()).cast<double>(), v, t);
  return sum / static_cast<double>(moved.size());
}

TEST(EditMirror, ThePlaneOfTheIdleHumanoidsCentersIsItsMiddle) {
  const test::Humanoid& h = humanoid(synth::Clip::Idle, 6, 5000, 900);
  EditSession session(h.sequence);
  const double spacing = session.trajectoryAffinity().spacing();
  const MirrorPlane plane = findMirrorPlane(session.centers(0));
  const double degrees =
      std::acos(std::min(1.0f, std::abs(plane.normal.x()))) * 180.0 / std::numbers::pi;
  RecordProperty("normal_error_deg", std::to_string(degrees));
  RecordProperty("offset_in_spacings", std::to_string(plane.offset / spacing));
  EXPECT_LT(degrees, 2.0);
  // The centers are sampled without regard to symmetry, so their own middle is off the
  // body's by a fraction of a spacing.
  std::cout << "mirror plane from the centers: normal off by " << degrees << "°, offset "
            << plane.offset / spacing << " spacings\n";
  EXPECT_LT(std::abs(plane.offset), 0.5 * spacing);
}

TEST(EditMirror, AMirroredEditOfTheIdleClipIsSymmetricAndOneStep) {
  const test::Humanoid& h = humanoid(synth::Clip::Idle, 6, 5000, 900);
  EditDocument doc(std::make_unique<EditSession>(h.sequence));
  const double spacing = doc.session().trajectoryAffinity().spacing();
  const MirrorPlane plane{Eigen::Vector3f::UnitX(), 0.0f};  // the ground truth's
  doc.setMirror(plane);
  // The left shoulder's center nearest (0.2, 1.35, 0.05), pulled out and up.
  const Points c0 = doc.session().centers(0);
  Eigen::Index effector = 0;
  (c0.rowwise() - Eigen::RowVector3f(0.2f, 1.35f, 0.05f))
      .rowwise()
      .squaredNorm()
      .minCoeff(&effector);
  Brush brush;
  brush.falloff = Falloff::gaussianRadius(defaultBrushRadius(spacing));
  doc.commit(doc.strokeOf(
      0, TranslateCenter{static_cast<int32_t>(effector), Eigen::Vector3f(0.03f, 0.02f, 0.01f)},
      brush, {}));
  ASSERT_EQ(doc.rows().size(), 1u);
  const Points& before = h.sequence.frames[0].vertices;
  const Triangles& t = h.sequence.frames[0].triangles;
  const Points after = doc.session().vertices(0);
  std::vector<int> moved, movedLeft, movedRight;
  for (int i = 0; i < before.rows(); ++i)
    if ((after.row(i) - before.row(i)).norm() > 1e-3f)
      (before(i, 0) > 0 ? movedLeft : movedRight).push_back(i), moved.push_back(i);
  ASSERT_GT(movedLeft.size(), 20u);
  ASSERT_GT(movedRight.size(), 20u) << "the mirror moved nothing on the right";
  const double edited = mirrorDistance(after, t, moved, plane);
  const double original = mirrorDistance(before, t, moved, plane);
  RecordProperty("mirror_distance_in_spacings", std::to_string(edited / spacing));
  RecordProperty("unedited_in_spacings", std::to_string(original / spacing));
  std::cout << "mirror distance " << edited / spacing << " spacings (unedited surface "
            << original / spacing << ")\n";
  EXPECT_LT(edited, 0.05 * spacing);
  // Without the mirror the same edit is far from symmetric (the test can tell).
  EditDocument one(std::make_unique<EditSession>(h.sequence));
  one.commit(one.strokeOf(
      0, TranslateCenter{static_cast<int32_t>(effector), Eigen::Vector3f(0.03f, 0.02f, 0.01f)},
      brush, {}));
  const double oneSided = mirrorDistance(one.session().vertices(0), t, movedLeft, plane);
  RecordProperty("unmirrored_in_spacings", std::to_string(oneSided / spacing));
  EXPECT_GT(oneSided, 0.05 * spacing);
  // Undone as one step: every frame as it was, bit for bit.
  doc.undo();
  for (int f = 0; f < doc.session().frameCount(); ++f)
    EXPECT_TRUE(test::bitIdentical(doc.session().vertices(f), h.sequence.frames[f].vertices));
}

TEST(EditMirror, TheLogRecordsThePlane) {
  Stroke s;
  s.mirror = MirrorPlane{Eigen::Vector3f(0.6f, 0.8f, 0.0f), 0.25f};
  const Stroke back = strokeFromJson(nlohmann::json::parse(toJson(s).dump()));
  ASSERT_TRUE(back.mirror.has_value());
  EXPECT_EQ(back.mirror->normal, s.mirror->normal);
  EXPECT_EQ(back.mirror->offset, s.mirror->offset);
  EXPECT_FALSE(toJson(Stroke{}).contains("mirror"));
}

TEST(EditMirror, AMirroredRigidMoveIsTheReflectionOfTheMove) {
  const MirrorPlane plane{Eigen::Vector3f(0.6f, 0.0f, 0.8f), 0.5f};
  Points centers(2, 3);
  centers.row(0) = Eigen::RowVector3f(1.2f, 0.3f, -0.4f);
  centers.row(1) = plane.reflect(centers.row(0).transpose()).transpose();
  Stroke s;
  RigidEffector move{
      0,
      Eigen::Quaternionf(Eigen::AngleAxisf(0.7f, Eigen::Vector3f(0.2f, 0.5f, 0.8f).normalized())),
      Eigen::Vector3f(0.1f, -0.2f, 0.05f)};
  s.operation = move;
  const Stroke m = mirroredStroke(s, centers, plane);
  const auto& mirrored = std::get<RigidEffector>(m.operation);
  ASSERT_EQ(mirrored.center, 1);
  // x ↦ c + R (x − c) + t, seen in the mirror, is the mirrored move of the mirrored point.
  const Eigen::Vector3f c = centers.row(0).transpose(), c1 = centers.row(1).transpose();
  for (const Eigen::Vector3f& x :
       {Eigen::Vector3f(0.3f, 0.9f, 0.1f), Eigen::Vector3f(-1, 2, 0.5f)}) {
    const Eigen::Vector3f direct = plane.reflect(c + move.rotation * (x - c) + move.translation);
    const Eigen::Vector3f viaMirror =
        c1 + mirrored.rotation.normalized() * (plane.reflect(x) - c1) + mirrored.translation;
    EXPECT_LT((direct - viaMirror).norm(), 1e-5f);
  }
}

}  // namespace
}  // namespace tvm
