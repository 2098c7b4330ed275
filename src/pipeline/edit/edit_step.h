#pragma once
// What one committed stroke changed: per frame, the centers it moved with their offsets and
// rotations before and after (sparse: nothing for frames and centers it left alone), so the
// step can be undone and redone bit for bit (EditSession::apply).
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "pipeline/model/geometry.h"

namespace tvm {

struct FrameDelta {
  int frame = 0;
  std::vector<int32_t> centers;        // ascending
  Points offsetsBefore, offsetsAfter;  // #changed × 3
  // Empty when the step changed no rotation in this frame.
  std::vector<Eigen::Quaternionf> rotationsBefore, rotationsAfter;

  size_t bytes() const {
    return sizeof(FrameDelta) + centers.size() * 4 + 2 * 12 * centers.size() +
           (rotationsBefore.size() + rotationsAfter.size()) * sizeof(Eigen::Quaternionf);
  }
};

struct EditStep {
  std::vector<FrameDelta> frames;  // frames the step changed, ascending
  size_t bytes() const {
    size_t b = sizeof(EditStep);
    for (const FrameDelta& f : frames)
      b += f.bytes();
    return b;
  }
};

}  // namespace tvm
