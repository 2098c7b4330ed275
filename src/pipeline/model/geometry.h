#pragma once
// Array types shared by the whole pipeline. Points are row-major (xyz contiguous) so VTK can
// wrap the buffer without a copy.
#include <Eigen/Core>
#include <cstdint>

namespace tvm {

using Points = Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor>;       // #P × 3
using Triangles = Eigen::Matrix<int32_t, Eigen::Dynamic, 3, Eigen::RowMajor>;  // #F × 3

struct Mesh {
  Points vertices;      // #V × 3
  Triangles triangles;  // #F × 3, indices into vertices
};

// A rigid motion p ↦ rotation · p + translation.
struct RigidTransform {
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();
  Eigen::Vector3f translation = Eigen::Vector3f::Zero();
};

}  // namespace tvm
