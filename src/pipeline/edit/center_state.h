#pragma once
// The edited state of one frame's centers, relative to the original tracking: center i is at
// original_i + offsets_i, and turned by rotations_i about itself (identity unless a rotation
// edit reached it). Stored as offsets, not positions, so "no edit" is exactly zero and equal
// displacements stay exactly equal, whatever the original coordinates.
#include <Eigen/Geometry>
#include <vector>

#include "pipeline/model/geometry.h"

namespace tvm {

struct CenterState {
  Points offsets;                             // #K × 3
  std::vector<Eigen::Quaternionf> rotations;  // #K, unit

  static CenterState identity(int centers) {
    CenterState s;
    s.offsets = Points::Zero(centers, 3);
    s.rotations.assign(centers, Eigen::Quaternionf::Identity());
    return s;
  }
  int size() const { return static_cast<int>(offsets.rows()); }
  bool rotated(int i) const { return rotations[i].coeffs() != Eigen::Vector4f(0, 0, 0, 1); }
  // Current positions: original + offsets (#K × 3).
  Points positions(const Points& original) const { return original + offsets; }
};

}  // namespace tvm
