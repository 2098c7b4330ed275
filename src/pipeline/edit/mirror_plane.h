#pragma once
// Symmetry: a mirror plane n · x = offset (n unit), the reflection across it, the plane a
// frame's centers are most symmetric about, and the nearest mirrored center map (center i ↦
// the center nearest i's reflection), by which a stroke's mirror image is made.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "pipeline/model/geometry.h"

namespace tvm {

struct MirrorPlane {
  Eigen::Vector3f normal = Eigen::Vector3f::UnitX();  // unit
  float offset = 0;

  Eigen::Vector3f reflect(const Eigen::Vector3f& p) const {
    return p - 2.0f * (normal.dot(p) - offset) * normal;
  }
  Eigen::Vector3f reflectVector(const Eigen::Vector3f& v) const {
    return v - 2.0f * normal.dot(v) * normal;
  }
  // The reflection as a matrix (det −1): S = I − 2 n nᵀ.
  Eigen::Matrix3f matrix() const {
    return Eigen::Matrix3f::Identity() - 2.0f * normal * normal.transpose();
  }
};

// Throws Error unless the normal is finite and non-zero (it is normalised) and the offset
// finite.
MirrorPlane validMirrorPlane(const Eigen::Vector3f& normal, float offset);

// The plane `centers` (#K × 3, K ≥ 2) are most symmetric about: starting from each principal
// plane through the centroid, matches of each reflected center to its nearest center refit
// the plane (normal: the main direction of the closer half of the matched pairs'
// differences; offset: their midpoints') until it settles, then the offset is searched for
// the smallest mean mirror distance; the start with the smallest one wins.
MirrorPlane findMirrorPlane(const Points& centers);

// Mean over centers of the distance from a center's reflection to the nearest center.
double meanMirrorDistance(const Points& centers, const MirrorPlane& plane);

// Center i ↦ the center nearest i's reflection (ties by index).
std::vector<int32_t> mirroredCenterMap(const Points& centers, const MirrorPlane& plane);

}  // namespace tvm
