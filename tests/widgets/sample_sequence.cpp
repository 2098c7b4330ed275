#include "widgets/sample_sequence.h"

#include <cmath>
#include <numbers>

#include "pipeline/formats/sequence_writer.h"

namespace tvm::test {

namespace {

Mesh uvSphere(int rings, int segments, float radius) {
  Mesh mesh;
  const int poles = 2, ringVertices = (rings - 1) * segments;
  mesh.vertices.resize(poles + ringVertices, 3);
  mesh.vertices.row(0) << 0.0f, radius, 0.0f;
  mesh.vertices.row(1) << 0.0f, -radius, 0.0f;
  for (int r = 1; r < rings; ++r) {
    const double theta = std::numbers::pi * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double phi = 2.0 * std::numbers::pi * s / segments;
      mesh.vertices.row(poles + (r - 1) * segments + s)
          << static_cast<float>(radius * std::sin(theta) * std::cos(phi)),
          static_cast<float>(radius * std::cos(theta)),
          static_cast<float>(radius * std::sin(theta) * std::sin(phi));
    }
  }
  auto at = [&](int r, int s) { return poles + (r - 1) * segments + (s % segments); };
  const int triangles = 2 * segments + 2 * segments * (rings - 2);
  mesh.triangles.resize(triangles, 3);
  int t = 0;
  // Counter-clockwise seen from outside, so normals point outwards.
  for (int s = 0; s < segments; ++s) {
    mesh.triangles.row(t++) << 0, at(1, s + 1), at(1, s);
    mesh.triangles.row(t++) << 1, at(rings - 1, s), at(rings - 1, s + 1);
  }
  for (int r = 1; r < rings - 1; ++r) {
    for (int s = 0; s < segments; ++s) {
      mesh.triangles.row(t++) << at(r, s), at(r, s + 1), at(r + 1, s);
      mesh.triangles.row(t++) << at(r, s + 1), at(r + 1, s + 1), at(r + 1, s);
    }
  }
  return mesh;
}

// Roughly even points on a sphere (a Fibonacci spiral).
Points spherePoints(int count, float radius) {
  Points points(count, 3);
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    const double y = 1.0 - 2.0 * (i + 0.5) / count;
    const double ring = std::sqrt(1.0 - y * y);
    points.row(i) << static_cast<float>(radius * ring * std::cos(golden * i)),
        static_cast<float>(radius * y), static_cast<float>(radius * ring * std::sin(golden * i));
  }
  return points;
}

}  // namespace

Sequence makeSphereSequence(const SphereSequenceOptions& options) {
  Sequence sequence;
  sequence.name = "spheres";
  sequence.fps = 25.0;
  sequence.layout = FolderLayout::Subfolders;
  sequence.centersFormat = options.centers > 0 ? CentersFormat::Xyz : CentersFormat::None;
  const Mesh sphere = uvSphere(options.rings, options.segments, options.radius);
  const Points centers = spherePoints(options.centers, 0.5f * options.radius);
  for (int f = 0; f < options.frames; ++f) {
    const Eigen::RowVector3f offset = options.step.transpose() * static_cast<float>(f);
    Frame frame;
    frame.vertices = sphere.vertices.rowwise() + offset;
    frame.triangles = sphere.triangles;
    if (options.centers > 0) frame.centers = Points(centers.rowwise() + offset);
    sequence.frames.push_back(std::move(frame));
  }
  return sequence;
}

void writeSequenceFolder(const Sequence& sequence, const std::filesystem::path& folder) {
  saveSequence(sequence, folder, {});
}

}  // namespace tvm::test
