// The hierarchical winding-number voxelizer (signed ray count of the mesh closed by its
// boundary cap, minus the cap's winding number) against the exact winding number at every
// voxel of small open meshes, at random voxels of an open humanoid, and the open humanoid's
// volume against its closed mesh's.
#include <gtest/gtest.h>

#include <random>

#include "pipeline/track/boundary_cap.h"
#include "pipeline/track/parity_voxelizer.h"
#include "pipeline/track/winding_number.h"
#include "pipeline/track/winding_voxelizer.h"
#include "synth/humanoid_generator.h"
#include "track_test_helpers.h"

namespace tvm {
namespace {

// The mesh without the triangles whose centroid lies above the plane n·x = offset.
Mesh cutAbove(const Mesh& mesh, const Eigen::Vector3d& n, double offset) {
  Mesh out;
  out.vertices = mesh.vertices;
  out.triangles.resize(mesh.triangles.rows(), 3);
  Eigen::Index row = 0;
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (int c = 0; c < 3; ++c)
      centroid += mesh.vertices.row(mesh.triangles(t, c)).cast<double>().transpose() / 3;
    if (n.dot(centroid) <= offset) out.triangles.row(row++) = mesh.triangles.row(t);
  }
  out.triangles.conservativeResize(row, 3);
  return out;
}

Mesh concatenated(const Mesh& a, const Mesh& b) {
  Mesh out;
  out.vertices.resize(a.vertices.rows() + b.vertices.rows(), 3);
  out.vertices << a.vertices, b.vertices;
  out.triangles.resize(a.triangles.rows() + b.triangles.rows(), 3);
  out.triangles << a.triangles, (b.triangles.array() + static_cast<int32_t>(a.vertices.rows()));
  return out;
}

// Every voxel against the exact winding number: disagreements only where the exact value is
// within `tolerance` of ½ (there the fast approximation may fall on either side).
struct Comparison {
  int64_t disagreements = 0, borderline = 0, inside = 0;
};
Comparison compareWithExact(const Mesh& mesh, const VoxelGrid& grid, double tolerance) {
  const GridSpec& s = grid.spec();
  Comparison r;
  for (int k = 0; k < s.dims.z(); ++k)
    for (int j = 0; j < s.dims.y(); ++j)
      for (int i = 0; i < s.dims.x(); ++i) {
        const double w = windingNumber(mesh, s.voxelCenter(i, j, k));
        r.inside += w > 0.5;
        if (grid.inside(i, j, k) == (w > 0.5)) continue;
        (std::abs(w - 0.5) < tolerance ? r.borderline : r.disagreements) += 1;
      }
  return r;
}

TEST(TrackBoundaryCap, ClosesOpenMeshesAndIsEmptyForClosedOnes) {
  const Mesh torus = test::torusMesh(1.0, 0.4, 24, 12);
  EXPECT_EQ(boundaryCap(torus).triangles.rows(), 0);
  // One vertex copy per triangle: welding finds the shared edges.
  Mesh soup;
  soup.vertices.resize(3 * torus.triangles.rows(), 3);
  soup.triangles.resize(torus.triangles.rows(), 3);
  for (Eigen::Index t = 0; t < torus.triangles.rows(); ++t)
    for (int c = 0; c < 3; ++c) {
      soup.vertices.row(3 * t + c) = torus.vertices.row(torus.triangles(t, c));
      soup.triangles(t, c) = static_cast<int32_t>(3 * t + c);
    }
  EXPECT_EQ(boundaryCap(soup).triangles.rows(), 0);

  for (const Mesh& open : {test::withHoles(torus, 7),
                           cutAbove(torus, Eigen::Vector3d(0.3, 0.2, 1).normalized(), 0.1)}) {
    const Mesh cap = boundaryCap(open);
    EXPECT_GT(cap.triangles.rows(), 0);
    // The mesh and its cap together have no boundary left.
    Mesh closed = open;
    closed.vertices = cap.vertices;  // the cap's vertex list extends the mesh's
    closed.triangles.resize(open.triangles.rows() + cap.triangles.rows(), 3);
    closed.triangles << open.triangles, cap.triangles;
    EXPECT_EQ(boundaryCap(closed).triangles.rows(), 0);
  }
}

TEST(TrackWindingVoxelizer, MatchesTheExactWindingNumberAtEveryVoxelOfOpenMeshes) {
  const Mesh torus = test::torusMesh(1.0, 0.4, 40, 20);
  // A torus with holes, one cut wide open (w varies smoothly across the opening), and two
  // overlapping closed tori (w = 2 where they overlap).
  const Mesh shifted = [&] {
    Mesh m = test::torusMesh(1.0, 0.4, 30, 16);
    m.vertices.col(0).array() += 0.5f;
    return m;
  }();
  const std::vector<Mesh> meshes = {test::withHoles(torus, 11),
                                    cutAbove(torus, Eigen::Vector3d(0.3, 0.2, 1).normalized(), 0.1),
                                    concatenated(torus, shifted)};
  for (size_t m = 0; m < meshes.size(); ++m) {
    SCOPED_TRACE(m);
    const GridSpec spec = gridSpecForMesh(meshes[m], 28);
    const VoxelGrid grid = voxelizeByWindingNumber(meshes[m], spec);
    const Comparison c = compareWithExact(meshes[m], grid, 0.02);
    EXPECT_GT(c.inside, 1000);
    EXPECT_EQ(c.disagreements, 0);
    EXPECT_LE(c.borderline, c.inside / 500);
    // The per-voxel fast evaluation agrees the same way.
    const Comparison direct =
        compareWithExact(meshes[m], voxelizeByWindingNumberPerVoxel(meshes[m], spec), 0.02);
    EXPECT_EQ(direct.disagreements, 0);
  }
}

synth::SynthSample humanoid(bool open) {
  synth::SynthOptions o;
  o.frames = 1;
  o.vertices = 6000;
  if (open) {
    o.defects.openFloor = true;
    o.defects.holes = 12;
  }
  return synth::synthesize(o);
}

TEST(TrackWindingVoxelizer, OpenHumanoidAgreesWithTheExactWindingNumberAtRandomVoxels) {
  const Mesh open = humanoid(true).meshes[0];
  ASSERT_GT(boundaryCap(open).triangles.rows(), 0);
  const GridSpec spec = gridSpecForMesh(open, 256);
  WindingVoxelizerStats stats;
  const VoxelGrid grid = voxelizeByWindingNumber(open, spec, 2.0, &stats);
  // Far fewer cap queries than voxels: blocks away from the holes are decided at once.
  EXPECT_GT(stats.capTriangles, 0);
  EXPECT_LT(stats.capEvaluations, spec.dims.prod() / 20);
  std::mt19937 rng(3);
  int disagreements = 0, inside = 0;
  for (int n = 0; n < 400; ++n) {
    // Half the samples near the floor, where the soles are open.
    const int i = std::uniform_int_distribution<int>(0, spec.dims.x() - 1)(rng);
    const int j = std::uniform_int_distribution<int>(0, spec.dims.y() - 1)(rng);
    const int k = std::uniform_int_distribution<int>(0, n % 2 ? spec.dims.z() - 1 : 12)(rng);
    const double w = windingNumber(open, spec.voxelCenter(i, j, k));
    inside += w > 0.5;
    if (std::abs(w - 0.5) > 0.02 && grid.inside(i, j, k) != (w > 0.5)) ++disagreements;
  }
  EXPECT_GT(inside, 8);
  EXPECT_EQ(disagreements, 0);
}

TEST(TrackWindingVoxelizer, OpenHumanoidVolumeIsWithinTwoPercentOfTheClosedOne) {
  const Mesh closed = humanoid(false).meshes[0];
  const Mesh open = humanoid(true).meshes[0];
  ASSERT_EQ(boundaryCap(closed).triangles.rows(), 0);
  ASSERT_GT(boundaryCap(open).triangles.rows(), 0);
  const GridSpec spec = gridSpecForMesh(closed, 192);
  const double reference = static_cast<double>(voxelizeByParity(closed, spec).occupiedCount());
  const double winding = static_cast<double>(voxelizeByWindingNumber(open, spec).occupiedCount());
  EXPECT_NEAR(winding, reference, 0.02 * reference);
  // Parity on the open mesh is wrong (rays through a hole see one crossing), so the check
  // can tell.
  const double parity = static_cast<double>(voxelizeByParity(open, spec).occupiedCount());
  EXPECT_GT(std::abs(parity - reference), 0.02 * reference);
}

}  // namespace
}  // namespace tvm
