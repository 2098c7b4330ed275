// The paint tool's line-of-sight index gives the brute force's answer (every triangle
// tested) for every segment: lines of sight from far outside, segments between the mesh's
// own vertices (ends on the surface, through edges and corners), axis-aligned segments along
// vertex coordinates, and segments ending exactly on a triangle; and from outside a closed
// surface to a point inside, it always finds a crossing.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <random>

#include "app/gui/surface_segment_index.h"

namespace tvm {
namespace {

// A closed UV sphere with a bumpy radius, plus a second, smaller one beside it.
void addSphere(Points& vertices, Triangles& triangles, const Eigen::Vector3f& middle, float radius,
               int rings, int segments, std::mt19937& random) {
  std::uniform_real_distribution<float> bump(0.85f, 1.15f);
  const auto first = static_cast<int32_t>(vertices.rows());
  const int count = 2 + (rings - 1) * segments;
  vertices.conservativeResize(vertices.rows() + count, 3);
  Eigen::Index at = first;
  vertices.row(at++) = middle.transpose() + Eigen::RowVector3f(0, 0, radius);
  for (int r = 1; r < rings; ++r) {
    const float theta = std::numbers::pi_v<float> * static_cast<float>(r) / rings;
    for (int s = 0; s < segments; ++s) {
      const float phi = 2.0f * std::numbers::pi_v<float> * static_cast<float>(s) / segments;
      const Eigen::Vector3f direction(std::sin(theta) * std::cos(phi),
                                      std::sin(theta) * std::sin(phi), std::cos(theta));
      vertices.row(at++) = (middle + radius * bump(random) * direction).transpose();
    }
  }
  const int32_t south = first + count - 1;
  vertices.row(south) = middle.transpose() + Eigen::RowVector3f(0, 0, -radius);
  auto ring = [&](int r, int s) { return first + 1 + (r - 1) * segments + (s % segments); };
  std::vector<Eigen::RowVector3i> faces;
  for (int s = 0; s < segments; ++s) {
    faces.emplace_back(first, ring(1, s), ring(1, s + 1));
    faces.emplace_back(south, ring(rings - 1, s + 1), ring(rings - 1, s));
    for (int r = 1; r + 1 < rings; ++r) {
      faces.emplace_back(ring(r, s), ring(r + 1, s), ring(r + 1, s + 1));
      faces.emplace_back(ring(r, s), ring(r + 1, s + 1), ring(r, s + 1));
    }
  }
  const Eigen::Index old = triangles.rows();
  triangles.conservativeResize(old + static_cast<Eigen::Index>(faces.size()), 3);
  for (size_t f = 0; f < faces.size(); ++f)
    triangles.row(old + static_cast<Eigen::Index>(f)) = faces[f];
}

TEST(SurfaceSegmentIndexTest, AnswersAsTheBruteForceForEverySegment) {
  std::mt19937 random(7);
  Points vertices(0, 3);
  Triangles triangles(0, 3);
  addSphere(vertices, triangles, Eigen::Vector3f(0, 0, 0), 1.0f, 40, 64, random);
  addSphere(vertices, triangles, Eigen::Vector3f(1.6f, 0.3f, 0), 0.4f, 12, 20, random);
  ASSERT_GT(triangles.rows(), 5000);
  const SurfaceSegmentIndex index(vertices, triangles);

  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<Eigen::Index> anyVertex(0, vertices.rows() - 1);
  std::uniform_int_distribution<Eigen::Index> anyTriangle(0, triangles.rows() - 1);
  auto vertex = [&](Eigen::Index i) { return Eigen::Vector3d(vertices.row(i).cast<double>()); };
  auto randomPoint = [&](double extent) {
    return Eigen::Vector3d(extent * unit(random), extent * unit(random), extent * unit(random));
  };
  int checked = 0, crossing = 0, mismatches = 0;
  auto check = [&](const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
    const bool expected = segmentCrossesSurface(vertices, triangles, from, to);
    if (index.crosses(from, to) != expected && ++mismatches <= 5)
      ADD_FAILURE() << "segment (" << from.transpose() << ") -> (" << to.transpose()
                    << "): brute force " << expected;
    ++checked;
    crossing += expected;
  };
  for (int i = 0; i < 600; ++i) {
    // A line of sight from an eye far outside to a point inside, on or beside the mesh.
    const Eigen::Vector3d eye = randomPoint(1.0).normalized() * 6.0;
    check(eye, randomPoint(1.8));
    // Closed form: the big sphere is closed around the origin, so the way in crosses it.
    check(eye, Eigen::Vector3d::Zero());
    EXPECT_TRUE(index.crosses(eye, Eigen::Vector3d::Zero())) << eye.transpose();
    // Between two of the mesh's own vertices (both ends on the surface).
    check(vertex(anyVertex(random)), vertex(anyVertex(random)));
    // Axis-aligned through a vertex's coordinates (ends on bin-aligned lines).
    const Eigen::Vector3d v = vertex(anyVertex(random));
    const int axis = i % 3;
    Eigen::Vector3d a = v, b = v;
    a[axis] = -3.0;
    b[axis] = 3.0;
    check(a, b);
    // Ending exactly on a triangle's centroid, from the eye and from inside.
    const Eigen::Index f = anyTriangle(random);
    const Eigen::Vector3d centroid =
        (vertex(triangles(f, 0)) + vertex(triangles(f, 1)) + vertex(triangles(f, 2))) / 3.0;
    check(eye, centroid);
    check(Eigen::Vector3d(0.01, -0.02, 0.03), centroid);
  }
  EXPECT_EQ(mismatches, 0) << "of " << checked;
  // Both answers were asked often enough to mean something.
  EXPECT_GT(crossing, checked / 5);
  EXPECT_LT(crossing, checked * 4 / 5);
}

TEST(SurfaceSegmentIndexTest, AnEmptyMeshHidesNothing) {
  const SurfaceSegmentIndex index(Points(0, 3), Triangles(0, 3));
  EXPECT_FALSE(index.crosses(Eigen::Vector3d(0, 0, 5), Eigen::Vector3d(0, 0, 0)));
}

}  // namespace
}  // namespace tvm
