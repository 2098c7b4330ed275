#pragma once
// One frame's current vertex positions where edits reached it. A full copy of every edited
// frame would cost more than the rest of the session (1000 frames × 100k vertices: 1.2 GB
// of new memory, and on this kind of machine fresh memory costs ~2.7–5 s per GB to fault
// in), while an edit only moves the vertices near its moved centers. So positions are kept
// in chunks of consecutive vertex indices (scanned and remeshed surfaces number their
// vertices with strong locality), only for chunks an edit wrote into, each chunk whole
// (starting as the originals); every other vertex is at its original position.
//
// A commit first stages its writes (new chunks, copied from the current ones) and installs
// them only once nothing can fail or be cancelled any more.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "pipeline/model/geometry.h"

namespace tvm {

class EditedVertices {
 public:
  static constexpr int kChunk = 64;  // vertices per chunk

  // Writes not visible yet: new versions of some chunks.
  class Staged {
   public:
    bool empty() const { return chunks_.empty(); }

   private:
    friend class EditedVertices;
    std::vector<std::pair<int32_t, std::unique_ptr<float[]>>> chunks_;
    std::vector<int32_t> slotOf_;  // per chunk of the frame: its index in chunks_, or −1
  };

  bool empty() const { return bytes_ == 0; }
  // Where vertex v is kept (`original`: the frame's original vertices, which a chunk starts
  // from the first time one of its vertices is asked for). Not thread-safe for one frame;
  // different frames are independent.
  float* at(const Points& original, int32_t v);
  // Where vertex v's new position goes in `staged`: its chunk copied from the current one
  // on first use. Changes nothing visible (it may reserve the chunk table).
  float* stage(Staged& staged, const Points& original, int32_t v);
  // Makes the staged writes current. Does not allocate or throw.
  void install(Staged& staged) noexcept;
  // The frame's current vertices: `original` with the edited chunks' positions.
  Points current(const Points& original) const;
  size_t memoryBytes() const { return bytes_ + chunks_.size() * sizeof(chunks_[0]); }

 private:
  std::unique_ptr<float[]> copyChunk(const Points& original, int32_t chunk) const;

  std::vector<std::unique_ptr<float[]>> chunks_;  // per chunk of the frame, null until written
  size_t bytes_ = 0;
};

}  // namespace tvm
