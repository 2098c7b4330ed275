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

// What a stroke did in the frame it was made in, beyond moving centers (for the status bar).
struct StrokeReport {
  int flowSteps = 1;          // > 1: applied as a flow of small steps (fold_guard.h)
  bool foldsAvoided = false;  // in one step the motion would have folded the surface
  float follow = 1;           // share of the edit the anchored surface point got (1: all)
  // Share of the motion the no-fold rule kept where even the flow would have turned a
  // triangle over (1: all of it).
  float kept = 1;
};

struct EditStep {
  std::vector<FrameDelta> frames;  // frames the step changed, ascending
  StrokeReport report;
  size_t bytes() const {
    size_t b = sizeof(EditStep);
    for (const FrameDelta& f : frames)
      b += f.bytes();
    return b;
  }
};

}  // namespace tvm
