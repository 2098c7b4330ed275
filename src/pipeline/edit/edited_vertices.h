#pragma once
// One frame's current vertex positions where edits reached it. A full copy of every edited
// frame would cost more than the rest of the session (1000 frames × 100k vertices: 1.2 GB
// of new memory, and on this kind of machine fresh memory costs ~3–5 s per GB to fault
// in), while an edit only moves the vertices near its moved centers. So only the vertices
// edits wrote are kept, as (index, position) sorted by index — 16 bytes each. Fixed chunks
// of consecutive indices were tried: a generated humanoid numbers its vertices slice by
// slice, so a local edit filled its 64-vertex chunks to ~22 % and kept 4.6× the memory.
//
// Writes are staged (stage, then prepare: sorted and merged with the current positions in
// new memory) and made current by install, which cannot fail: a commit stages every frame
// first and installs only once nothing can fail or be cancelled any more.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "pipeline/model/geometry.h"

namespace tvm {

class EditedVertices {
  struct Entry {
    int32_t vertex;
    float position[3];
  };

 public:
  // New positions not current yet.
  class Staged {
    friend class EditedVertices;
    std::vector<Entry> written_;  // as staged, each vertex at most once
    std::vector<Entry> merged_;   // after prepare: the frame's whole new state, unless
    bool inPlace_ = false;        // every written vertex is kept already
    bool prepared_ = false;
  };

  bool empty() const { return entries_.empty(); }
  // Stages vertex v's new position (each vertex at most once per Staged).
  static void stage(Staged& staged, int32_t v, const Eigen::Vector3f& p) {
    staged.written_.push_back({v, {p.x(), p.y(), p.z()}});
  }
  // Merges the staged positions with the current ones into new memory (none when only
  // vertices kept already were written). Changes nothing visible; throws only std::bad_alloc.
  void prepare(Staged& staged) const;
  // Makes prepared positions current (staged ones are prepared first). Does not throw once
  // prepared.
  void install(Staged& staged);
  // The frame's current vertices: `original` with the edited positions.
  Points current(const Points& original) const;
  size_t memoryBytes() const { return entries_.capacity() * sizeof(Entry); }

 private:
  std::vector<Entry> entries_;  // sorted by vertex
};

}  // namespace tvm
