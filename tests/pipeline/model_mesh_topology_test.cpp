// Topology counts on meshes whose answers are known by construction.
#include <gtest/gtest.h>

#include "pipeline/model/mesh_topology.h"

namespace tvm {
namespace {

Mesh tetrahedron(float offset = 0) {
  Mesh mesh;
  mesh.vertices.resize(4, 3);
  mesh.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  mesh.vertices.array() += offset;
  mesh.triangles.resize(4, 3);
  mesh.triangles << 0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2;
  return mesh;
}

Mesh concatenate(const Mesh& a, const Mesh& b) {
  Mesh mesh;
  mesh.vertices.resize(a.vertices.rows() + b.vertices.rows(), 3);
  mesh.vertices << a.vertices, b.vertices;
  mesh.triangles.resize(a.triangles.rows() + b.triangles.rows(), 3);
  mesh.triangles << a.triangles, (b.triangles.array() + int32_t(a.vertices.rows())).matrix();
  return mesh;
}

TEST(MeshTopology, ClosedTetrahedronIsWatertight) {
  const MeshTopology t = analyzeTopology(tetrahedron());
  EXPECT_EQ(t.edges, 6);
  EXPECT_EQ(t.boundaryEdges, 0);
  EXPECT_EQ(t.nonManifoldEdges, 0);
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.degenerateTriangles, 0);
  EXPECT_TRUE(t.watertight());
  // Euler characteristic of a sphere: V − E + F = 2.
  EXPECT_EQ(4 - t.edges + 4, 2);
}

TEST(MeshTopology, OpenTetrahedronHasThreeBoundaryEdges) {
  Mesh mesh = tetrahedron();
  mesh.triangles.conservativeResize(3, 3);
  const MeshTopology t = analyzeTopology(mesh);
  EXPECT_EQ(t.boundaryEdges, 3);
  EXPECT_FALSE(t.watertight());
}

TEST(MeshTopology, TwoSeparateBodiesAreTwoComponents) {
  const MeshTopology t = analyzeTopology(concatenate(tetrahedron(), tetrahedron(5)));
  EXPECT_EQ(t.components, 2);
  EXPECT_EQ(t.edges, 12);
  EXPECT_TRUE(t.watertight());
}

TEST(MeshTopology, ThreeTrianglesOnOneEdgeAreNonManifold) {
  Mesh mesh;
  mesh.vertices.resize(5, 3);
  mesh.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1;
  mesh.triangles.resize(3, 3);
  mesh.triangles << 0, 1, 2, 1, 0, 3, 0, 1, 4;
  const MeshTopology t = analyzeTopology(mesh);
  EXPECT_EQ(t.nonManifoldEdges, 1);
  EXPECT_EQ(t.boundaryEdges, 6);
  EXPECT_EQ(t.components, 1);
}

TEST(MeshTopology, DegenerateAndUnreferencedAreCountedNotRejected) {
  Mesh mesh = tetrahedron();
  mesh.vertices.conservativeResize(6, 3);
  mesh.vertices.row(4) << 2, 0, 0;  // collinear with vertices 0 and 1
  mesh.vertices.row(5) << 9, 9, 9;  // used by no triangle
  mesh.triangles.conservativeResize(6, 3);
  mesh.triangles.row(4) << 0, 1, 4;  // zero area
  mesh.triangles.row(5) << 2, 2, 3;  // repeated index
  const MeshTopology t = analyzeTopology(mesh);
  EXPECT_EQ(t.degenerateTriangles, 2);
  EXPECT_EQ(t.unreferencedVertices, 1);
  EXPECT_EQ(t.components, 1);
}

}  // namespace
}  // namespace tvm
