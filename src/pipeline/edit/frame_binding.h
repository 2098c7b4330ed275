#pragma once
// One frame's surface binding, built block by block on demand. Binding every vertex of a
// large sequence up front costs far more time and memory than an edit needs (1000 frames ×
// 100k vertices would take ~11 GB), while a stroke only moves the vertices near the centers
// it moved. So the frame's vertices are split into spatial blocks (cells of a coarse grid),
// each with a bound on how far its vertices' bound centers can be; an edit binds only the
// blocks within reach of its moved centers — and in them only the vertices a distance bound
// cannot prove unaffected — and what was bound stays cached.
//
// The block layout itself is built on first use (bindAll, or asking for a vertex's entries).
// Until then an edit scans the frame without keeping anything (forEachTouched,
// frame_scan.h): on a cold sequence of a thousand large frames the layout and the entries
// cost more fresh memory — and on a virtual machine fresh memory is slow to fault in — than
// binding the few vertices an edit moves, again, each time.
//
// Each vertex's entries come from VertexBinder and depend only on its position, so the
// result is the same whatever was bound before and in which order (bindSurface of the whole
// frame gives the same entries).
//
// Threading: every const call may overlap any other on the same object, from any thread —
// the workstation binds frames ahead on one worker (bindAll) while a commit on another
// visits the same frames (forEachTouched) and the GUI thread previews one. The layout is
// built once (the first caller builds it, the others wait), a block is bound under its own
// lock, and a bound vertex's entries never change or move, so they are read without one.
// Construction and destruction are not: nothing may use the object then.
#include <cstdint>
#include <functional>
#include <memory>
#include <span>

#include "pipeline/edit/surface_binding.h"

namespace tvm {

class FrameBinding {
 public:
  // Keeps references to `vertices` and `centers` (the frame's originals; they must outlive
  // this object and not change). Throws Error for zero centers. Cheap: a grid over the
  // centers; the vertices are not looked at until needed.
  FrameBinding(const Points& vertices, const Points& centers, const BindingSettings& settings);
  ~FrameBinding();
  FrameBinding(const FrameBinding&) = delete;
  FrameBinding& operator=(const FrameBinding&) = delete;

  // The grid over the frame's original centers the binding queries.
  const CenterGrid& centerGrid() const;
  int vertexCount() const;
  // Whether the block layout exists (built by bindAll and the by-vertex queries).
  bool laidOut() const;
  // Whether every block is bound (false before the layout exists; never builds it).
  bool fullyBound() const;

  // Calls visit(vertex, centers, weights) once for every vertex of the frame bound to a center
  // flagged in `moved` (one flag per center; `movedCenters` lists the same centers), from
  // this thread, in no particular order. A laid out frame binds what is missing and keeps
  // it; otherwise the frame is scanned and nothing is kept. The same vertices and entries
  // either way. Scratch lives for the call only.
  using TouchedVisitor = std::function<void(int32_t vertex, std::span<const int32_t> centers,
                                            std::span<const float> weights)>;
  void forEachTouched(std::span<const char> moved, std::span<const int32_t> movedCenters,
                      const TouchedVisitor& visit) const;

  // Binds every block, in parallel (blocks bound elsewhere are kept).
  void bindAll() const;

  // By vertex index: lays the frame out and binds the vertex's block when needed (for tests
  // and inspection).
  std::span<const int32_t> centersOf(int vertex) const;
  std::span<const float> weightsOf(int vertex) const;

  // Bytes held: the block layout and the bound blocks' entries.
  size_t memoryBytes() const;

 private:
  friend class FrameBindingInternals;  // the blocks, for tests (frame_binding_internals.h)
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tvm
