#pragma once
// One frame's current vertex positions where edits reached it. A full copy of every edited
// frame would cost more than the rest of the session (1000 frames × 100k vertices: 1.2 GB
// of new memory, and on this kind of machine fresh memory costs ~2.7 s per GB to fault in),
// while an edit only moves the vertices near its moved centers. So positions are kept per
// block of the frame's binding (frame_binding.h), only for blocks an edit wrote into, each
// block whole (starting as the originals); every other vertex is at its original position.
#include <cstddef>
#include <memory>
#include <vector>

#include "pipeline/edit/frame_binding.h"

namespace tvm {

class EditedVertices {
 public:
  bool empty() const { return bytes_ == 0; }
  // Where vertex i of `block` is kept (`original`: the frame's original vertices, which the
  // block's positions start from the first time one of them is asked for). Not thread-safe
  // for one frame; different frames are independent.
  float* at(const FrameBinding& binding, const Points& original, int block, int i);
  // The frame's current vertices: `original` with the edited blocks' positions.
  Points current(const FrameBinding& binding, const Points& original) const;
  size_t memoryBytes() const { return bytes_ + blocks_.size() * sizeof(blocks_[0]); }

 private:
  std::vector<std::unique_ptr<float[]>> blocks_;  // per binding block, null until written
  size_t bytes_ = 0;
};

}  // namespace tvm
