#pragma once
// FrameBinding's blocks, for the tests that check them against the whole-frame binding: the
// layout, which blocks a set of centers may reach, binding some of them, and their entries.
// Not for the editing engine's callers, who see only frame_binding.h.
#include <cstdint>
#include <span>
#include <vector>

#include "pipeline/edit/frame_binding.h"

namespace tvm {

class FrameBindingInternals {
 public:
  explicit FrameBindingInternals(const FrameBinding& binding) : impl_(*binding.impl_) {}

  int blockCount() const;  // builds the layout
  int boundBlockCount() const;
  // The blocks that may hold a vertex bound to one of `centers`, ascending (not bound yet).
  std::vector<int32_t> blocksNear(std::span<const int32_t> centers) const;
  // Binds the listed blocks that are not bound yet (serially).
  void bind(std::span<const int32_t> blocks) const;
  // Appends to `out` the positions i in `block` of its vertices bound to a center flagged in
  // `moved` (one flag per center), the vertices an edit moving those centers changes. Binds
  // only those of them not bound yet: a vertex whose possible nearest centers (by a distance
  // bound) include no flagged one is left as it is.
  void touchedVertices(int block, std::span<const char> moved, std::vector<int32_t>& out) const;
  // A block's vertices, and the entries of its i-th vertex (which must be bound: by bind,
  // bindAll, or touchedVertices listing it).
  std::span<const int32_t> blockVertices(int block) const;
  std::span<const int32_t> centersOf(int block, int i) const;
  std::span<const float> weightsOf(int block, int i) const;

 private:
  FrameBinding::Impl& impl_;
};

}  // namespace tvm
