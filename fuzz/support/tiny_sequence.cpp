#include "support/tiny_sequence.h"

#include <Eigen/Geometry>
#include <vector>

namespace tvm::fuzz {

namespace {

// An octahedron with every triangle split in four (vertices pushed onto the unit sphere).
Mesh subdividedOctahedron() {
  std::vector<Eigen::Vector3f> v = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                    {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
  const std::vector<Eigen::Vector3i> faces = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                              {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  std::vector<Eigen::Vector3i> out;
  const auto midpoint = [&](int a, int b) {
    const Eigen::Vector3f m = (v[a] + v[b]).normalized();
    for (size_t i = 0; i < v.size(); ++i)
      if ((v[i] - m).norm() < 1e-6f) return static_cast<int>(i);
    v.push_back(m);
    return static_cast<int>(v.size() - 1);
  };
  for (const Eigen::Vector3i& f : faces) {
    const int ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
    out.insert(out.end(), {{f[0], ab, ca}, {ab, f[1], bc}, {ca, bc, f[2]}, {ab, bc, ca}});
  }
  Mesh mesh;
  mesh.vertices.resize(static_cast<Eigen::Index>(v.size()), 3);
  for (size_t i = 0; i < v.size(); ++i)
    mesh.vertices.row(static_cast<Eigen::Index>(i)) = v[i].transpose();
  mesh.triangles.resize(static_cast<Eigen::Index>(out.size()), 3);
  for (size_t i = 0; i < out.size(); ++i)
    mesh.triangles.row(static_cast<Eigen::Index>(i)) = out[i].transpose();
  return mesh;
}

Sequence makeTinySequence() {
  const Mesh mesh = subdividedOctahedron();
  Points centers(10, 3);
  centers << 0, 0, 0, 0.5f, 0, 0, -0.5f, 0, 0, 0, 0.5f, 0, 0, -0.5f, 0, 0, 0, 0.5f, 0, 0, -0.5f,
      0.3f, 0.3f, 0.3f, -0.3f, -0.3f, 0.3f, 0.3f, -0.3f, -0.3f;
  Sequence sequence;
  sequence.name = "tiny";
  sequence.centersFormat = CentersFormat::Xyz;
  for (int f = 0; f < 3; ++f) {
    const Eigen::Matrix3f turn =
        Eigen::AngleAxisf(0.2f * static_cast<float>(f), Eigen::Vector3f::UnitY())
            .toRotationMatrix();
    const Eigen::RowVector3f shift(0.1f * static_cast<float>(f), 0, 0);
    Frame frame;
    frame.vertices = (mesh.vertices * turn.transpose()).rowwise() + shift;
    frame.triangles = mesh.triangles;
    frame.centers = Points((centers * turn.transpose()).rowwise() + shift);
    frame.meshFileName = "mesh_" + std::to_string(f) + ".obj";
    frame.centersFileName = "mesh_" + std::to_string(f) + ".xyz";
    sequence.frames.push_back(std::move(frame));
  }
  sequence.validate();
  return sequence;
}

}  // namespace

const Sequence& tinySequence() {
  static const Sequence sequence = makeTinySequence();
  return sequence;
}

}  // namespace tvm::fuzz
