// The parity voxelizer against the reference tracker's voxelization, re-implemented here from
// its description (Dvořák et al., ARAP volume tracking, the CPU voxel grid) and run brute
// force: every triangle against every column, every voxel's hits counted on their own.
// Closed-form cases check the semantics themselves: a ray along an edge or through a vertex
// counts every triangle it touches.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "pipeline/formats/obj_format.h"
#include "pipeline/track/parity_voxelizer.h"
#include "pipeline/track/tracking_settings.h"
#include "pipeline/track/voxelizer.h"
#include "support/test_paths.h"
#include "track_test_helpers.h"

namespace tvm {
namespace {

// The reference's grid, all in float32: box of the float vertices, a = longest side / res,
// ceil(side / a) cells per axis.
struct ReferenceGrid {
  float min[3];
  float a;
  int res[3];
};

struct FloatBox {
  float min[3], max[3];
};

FloatBox floatBox(const Mesh& mesh) {
  FloatBox b;
  for (int c = 0; c < 3; ++c)
    b.min[c] = b.max[c] = mesh.vertices(0, c);
  for (Eigen::Index v = 1; v < mesh.vertices.rows(); ++v)
    for (int c = 0; c < 3; ++c) {
      b.min[c] = std::min(b.min[c], mesh.vertices(v, c));
      b.max[c] = std::max(b.max[c], mesh.vertices(v, c));
    }
  return b;
}

ReferenceGrid referenceGridWithSize(const Mesh& mesh, float a) {
  const FloatBox b = floatBox(mesh);
  ReferenceGrid g{{b.min[0], b.min[1], b.min[2]}, a, {}};
  for (int c = 0; c < 3; ++c)
    g.res[c] = static_cast<int>(std::ceil((b.max[c] - b.min[c]) / a));
  return g;
}

ReferenceGrid referenceGrid(const Mesh& mesh, int maxRes) {
  const FloatBox b = floatBox(mesh);
  float maxSize = b.max[0] - b.min[0];
  maxSize = std::max(maxSize, b.max[1] - b.min[1]);
  maxSize = std::max(maxSize, b.max[2] - b.min[2]);
  return referenceGridWithSize(mesh, maxSize / maxRes);
}

void expectSpecIs(const GridSpec& spec, const ReferenceGrid& g) {
  EXPECT_EQ(spec.origin, Eigen::Vector3d(g.min[0], g.min[1], g.min[2]));
  EXPECT_EQ(spec.voxelSize, static_cast<double>(g.a));
  EXPECT_EQ(spec.dims, Eigen::Vector3i(g.res[0], g.res[1], g.res[2]));
}

// The z of every triangle the reference's ray through (qx, qy) meets: point in triangle in
// double from float32 differences (inclusive), then the triangle's plane in float32.
std::vector<float> referenceDepths(const Mesh& mesh, const std::vector<int>& triangles, float qx,
                                   float qy) {
  std::vector<float> depths;
  for (int t : triangles) {
    const auto p1 = mesh.vertices.row(mesh.triangles(t, 0));
    const auto p2 = mesh.vertices.row(mesh.triangles(t, 1));
    const auto p3 = mesh.vertices.row(mesh.triangles(t, 2));
    const double e1x = p2.x() - p1.x(), e1y = p2.y() - p1.y();
    const double e2x = p3.x() - p1.x(), e2y = p3.y() - p1.y();
    const double dx = qx - p1.x(), dy = qy - p1.y();
    const double area = e1x * e2y - e1y * e2x;
    if (std::abs(area) < std::numeric_limits<double>::denorm_min()) continue;
    const double alpha = (e1x * dy - e1y * dx) / area;
    const double beta = (dx * e2y - dy * e2x) / area;
    if (alpha < 0 || beta < 0 || (1 - alpha - beta) < 0) continue;
    const Eigen::RowVector3f v1 = p2 - p1, v2 = p3 - p1;
    const Eigen::RowVector3f n(v1.y() * v2.z() - v1.z() * v2.y(), v1.z() * v2.x() - v1.x() * v2.z(),
                               v1.x() * v2.y() - v1.y() * v2.x());
    const float d = -((p1.x() * n.x() + p1.y() * n.y()) + p1.z() * n.z());
    depths.push_back((-d - n.x() * qx - n.y() * qy) / n.z());
  }
  return depths;
}

// For every column x + res_x · y, the triangles whose xy box comes within a voxel of it: only
// to save time, rounding cannot bring a farther one in.
std::vector<std::vector<int>> nearbyTriangles(const Mesh& mesh, const ReferenceGrid& g) {
  std::vector<std::vector<int>> near(static_cast<size_t>(g.res[0]) * g.res[1]);
  const auto column = [&](float v, int axis) {  // nearest column, clamped
    const double c = std::round((v - g.min[axis]) / g.a - 0.5);
    return static_cast<int>(std::clamp(c, 0.0, g.res[axis] - 1.0));
  };
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    Eigen::RowVector3f lo = mesh.vertices.row(mesh.triangles(t, 0)), hi = lo;
    for (int c = 1; c < 3; ++c) {
      lo = lo.cwiseMin(mesh.vertices.row(mesh.triangles(t, c)));
      hi = hi.cwiseMax(mesh.vertices.row(mesh.triangles(t, c)));
    }
    for (int y = column(lo.y(), 1) - 1; y <= column(hi.y(), 1) + 1; ++y)
      for (int x = column(lo.x(), 0) - 1; x <= column(hi.x(), 0) + 1; ++x)
        if (x >= 0 && y >= 0 && x < g.res[0] && y < g.res[1])
          near[x + static_cast<size_t>(g.res[0]) * y].push_back(static_cast<int>(t));
  }
  return near;
}

// Voxels where `grid` differs from the reference on grid g: for every voxel, the hits
// strictly below its sample point counted, odd = inside.
int64_t mismatches(const Mesh& mesh, const ReferenceGrid& g, const VoxelGrid& grid) {
  const std::vector<std::vector<int>> near = nearbyTriangles(mesh, g);
  int64_t bad = 0;
  for (int x = 0; x < g.res[0]; ++x)
    for (int y = 0; y < g.res[1]; ++y) {
      const float qx = g.min[0] + (x * g.a + g.a / 2), qy = g.min[1] + (y * g.a + g.a / 2);
      const std::vector<float> depths =
          referenceDepths(mesh, near[x + static_cast<size_t>(g.res[0]) * y], qx, qy);
      float zf = g.min[2] + g.a / 2;
      for (int z = 0; z < g.res[2]; ++z) {
        const auto below =
            std::count_if(depths.begin(), depths.end(), [&](float d) { return d < zf; });
        bad += (below % 2 != 0) != grid.inside(x, y, z);
        zf += g.a;
      }
    }
  return bad;
}

// The parity voxels of `mesh` on the reference's grid at `res`, checked voxel for voxel.
void expectReferenceVoxels(const Mesh& mesh, int res) {
  const ReferenceGrid g = referenceGrid(mesh, res);
  const GridSpec spec = gridSpecForMesh(mesh, res);
  expectSpecIs(spec, g);
  if (spec.dims != Eigen::Vector3i(g.res[0], g.res[1], g.res[2])) return;
  const VoxelGrid grid = voxelizeByParity(mesh, spec);
  EXPECT_GT(grid.occupiedCount(), 0);
  EXPECT_EQ(mismatches(mesh, g, grid), 0) << "of " << spec.dims.prod() << " voxels";
}

// Octahedron with the box [lo, hi]: apexes at the middles of the box's faces. Every face is
// listed from its z apex, so the edges to it start at the face's first vertex (where the
// barycentric test has exact zeros).
Mesh octahedron(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  const Eigen::Vector3f c = (lo + hi) / 2;
  Mesh mesh;
  mesh.vertices.resize(6, 3);
  mesh.vertices << hi.x(), c.y(), c.z(), lo.x(), c.y(), c.z(), c.x(), hi.y(), c.z(),  //
      c.x(), lo.y(), c.z(), c.x(), c.y(), hi.z(), c.x(), c.y(), lo.z();
  mesh.triangles.resize(8, 3);
  int t = 0;
  for (int z : {4, 5})
    for (int x : {0, 1})
      for (int y : {2, 3})
        mesh.triangles.row(t++) << z, x, y;
  return mesh;
}

// Box [lo, hi] whose top and bottom are split along the same diagonal, (lo.x, lo.y)–(hi.x, hi.y).
Mesh diagonalBox(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  Mesh mesh;
  mesh.vertices.resize(8, 3);
  for (int v = 0; v < 8; ++v)
    mesh.vertices.row(v) << (v & 1 ? hi : lo).x(), (v & 2 ? hi : lo).y(), (v & 4 ? hi : lo).z();
  mesh.triangles.resize(12, 3);
  mesh.triangles << 0, 3, 1, 0, 2, 3,  // bottom, split along 0–3
      4, 5, 7, 4, 7, 6,                // top, split along 4–7
      0, 1, 5, 0, 5, 4, 2, 6, 7, 2, 7, 3, 0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5;
  return mesh;
}

TEST(TrackParityReference, RaysAlongASharedDiagonalHitBothTrianglesTopAndBottom) {
  const Mesh box = diagonalBox({0, 0, 0}, {8, 8, 8});
  const GridSpec spec = gridSpecForMesh(box, 8);  // a = 1, rays at 0.5, 1.5, …
  ASSERT_EQ(spec.dims, Eigen::Vector3i(8, 8, 8));
  const VoxelGrid grid = voxelizeByParity(box, spec);
  // Column (i, i) runs along both diagonals: two hits at the bottom, two at the top, so
  // every sample has an even count below it.
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      for (int k = 0; k < 8; ++k)
        EXPECT_EQ(grid.inside(i, j, k), i != j) << i << " " << j << " " << k;
  expectReferenceVoxels(box, 8);
}

TEST(TrackParityReference, RaysThroughVerticesAndAlongEdgesCountEveryTriangleThere) {
  const Mesh mesh = octahedron({-4.5f, -4.5f, -4.5f}, {4.5f, 4.5f, 4.5f});
  const GridSpec spec = gridSpecForMesh(mesh, 9);  // a = 1: rays and samples at −4 … 4
  ASSERT_EQ(spec.dims, Eigen::Vector3i(9, 9, 9));
  const VoxelGrid grid = voxelizeByParity(mesh, spec);
  // |x| + |y| + |z| < 4.5 inside, except on the planes x = 0 and y = 0: there the ray runs
  // along the edges to the apexes (two triangles at the top, two at the bottom) or, at
  // x = y = 0, through both apexes (four and four).
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 9; ++j)
      for (int k = 0; k < 9; ++k) {
        const int x = i - 4, y = j - 4, z = k - 4;
        const bool inside = x != 0 && y != 0 && std::abs(x) + std::abs(y) + std::abs(z) < 4.5;
        EXPECT_EQ(grid.inside(i, j, k), inside) << x << " " << y << " " << z;
      }
  expectReferenceVoxels(mesh, 9);
  expectReferenceVoxels(mesh, 18);  // rays at half-integers: along edges only at the apex
}

TEST(TrackParityReference, AgreesInGeneralPosition) {
  // Off-centre, so every coordinate rounds; and the tilted torus, no edge on a ray.
  expectReferenceVoxels(octahedron({-4.2f, -1.7f, 2.1f}, {4.8f, 7.3f, 11.1f}), 9);
  expectReferenceVoxels(octahedron({-4.2f, -1.7f, 2.1f}, {4.8f, 7.3f, 11.1f}), 64);
  expectReferenceVoxels(diagonalBox({0.1f, -0.3f, 0.7f}, {8.1f, 7.7f, 8.7f}), 8);
  expectReferenceVoxels(test::torusMesh(1.0, 0.4, 32, 16), 40);
}

TEST(TrackParityReference, TheLongestSideHas512VoxelsWhereTheExactExtentGives513) {
  const Eigen::Vector3f lo(0.1f, 0.2f, 0.3f), hi(1.1f, 0.45f, 0.5f);
  // The premise: the float32 extent is 1, the exact one a little more.
  ASSERT_EQ(hi.x() - lo.x(), 1.0f);
  ASSERT_EQ(std::ceil((double(hi.x()) - double(lo.x())) / (1.0 / 512)), 513.0);
  const Mesh mesh = octahedron(lo, hi);
  EXPECT_EQ(gridSpecForMesh(mesh, 512).dims.x(), 512);
  expectReferenceVoxels(mesh, 512);
}

TEST(TrackParityReference, GridSpecsOfRealFramesAreTheReferences) {
  TVM_REQUIRE_SHARED(pent, "pent");
  for (int f = 0; f < 50; f += 7) {
    char name[32];
    std::snprintf(name, sizeof name, "mesh_%04d.obj", f);
    const Mesh mesh = readObj(pent / "meshes" / name);
    for (int res : {512, 500, 256, 127}) {
      SCOPED_TRACE(std::string(name) + " at " + std::to_string(res));
      expectSpecIs(gridSpecForMesh(mesh, res), referenceGrid(mesh, res));
    }
  }
}

TEST(TrackParityReference, RealFramesAgreeVoxelForVoxel) {
  TVM_REQUIRE_SHARED(pent, "pent");
  TVM_REQUIRE_SHARED(bcn, "bcn");
  expectReferenceVoxels(readObj(pent / "meshes" / "mesh_0000.obj"), 256);
  // At 512 the old double-precision hits gave 6 voxels of this frame the other way.
  expectReferenceVoxels(readObj(bcn / "meshes" / "frame_0000.obj"), 512);
  expectReferenceVoxels(readObj(bcn / "meshes" / "frame_0000.obj"), 128);
}

Sequence sequenceOf(const std::vector<Mesh>& meshes) {
  Sequence sequence;
  sequence.frames.resize(meshes.size());
  for (size_t f = 0; f < meshes.size(); ++f) {
    sequence.frames[f].vertices = meshes[f].vertices;
    sequence.frames[f].triangles = meshes[f].triangles;
  }
  return sequence;
}

TEST(TrackParityReference, PerFrameGridsAreTheReferencesAndTheSharedOneIsTheLargestFrames) {
  const std::vector<Mesh> meshes = {octahedron({0.1f, 0.2f, 0.3f}, {1.1f, 0.7f, 0.9f}),
                                    octahedron({-0.4f, 0.25f, 0.3f}, {0.9f, 1.0f, 0.8f}),
                                    octahedron({0.3f, -0.2f, 0.1f}, {0.8f, 0.35f, 0.6f})};
  const Sequence sequence = sequenceOf(meshes);
  VoxelizerOptions options;
  options.resolution = 96;
  options.insideTest = InsideTest::Parity;
  options.sequenceVoxelSize = false;
  const FrameVoxelizer perFrame(sequence, options);
  for (size_t f = 0; f < meshes.size(); ++f)
    expectSpecIs(perFrame.spec(f), referenceGrid(meshes[f], 96));

  options.sequenceVoxelSize = true;
  const FrameVoxelizer shared(sequence, options);
  const ReferenceGrid largest = referenceGrid(meshes[1], 96);  // longest side 1.3
  expectSpecIs(shared.spec(1), largest);
  // The other frames: the same float32 arithmetic on the shared size, from their own box.
  for (size_t f : {0u, 2u}) {
    const ReferenceGrid g = referenceGridWithSize(meshes[f], largest.a);
    expectSpecIs(shared.spec(f), g);
    EXPECT_EQ(mismatches(meshes[f], g, shared.voxelize(f)), 0) << f;
  }
}

TEST(TrackParityReference, TrackingJsonKeepsThePerFrameGrid) {
  TrackingSettings settings;
  settings.voxelizer.sequenceVoxelSize = false;
  EXPECT_FALSE(trackingSettingsFromJson(toJson(settings)).voxelizer.sequenceVoxelSize);
  settings.voxelizer.sequenceVoxelSize = true;
  EXPECT_TRUE(trackingSettingsFromJson(toJson(settings)).voxelizer.sequenceVoxelSize);
}

}  // namespace
}  // namespace tvm
