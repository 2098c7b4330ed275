#pragma once
// One frame's surface binding, built block by block on demand. Binding every vertex of a
// large sequence up front costs far more time and memory than an edit needs (1000 frames ×
// 100k vertices would take ~11 GB), while a stroke only moves the vertices near the centers
// it moved. So the frame's vertices are split into spatial blocks (cells of a coarse grid),
// each with a bound on how far its vertices' bound centers can be; an edit binds only the
// blocks within reach of its moved centers — and in them only the vertices a distance bound
// cannot prove unaffected — and what was bound stays cached.
//
// The block layout itself is built on first use (bindAll, bind, blocksNear, or asking for a
// vertex's entries). Until then an edit scans the frame without keeping anything
// (forEachTouched): on a cold sequence of a thousand large frames the layout and the
// entries cost more fresh memory — and on a virtual machine fresh memory is slow to fault
// in — than binding the few vertices an edit moves, again, each time.
//
// Each vertex's entries come from VertexBinder and depend only on its position, so the
// result is the same whatever was bound before and in which order (bindSurface of the whole
// frame gives the same entries).
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <span>
#include <vector>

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
  const CenterGrid& centerGrid() const { return binder_.grid(); }
  int vertexCount() const { return static_cast<int>(vertices_->rows()); }
  // Whether the block layout exists (built by the calls below that need it).
  bool laidOut() const { return laidOut_.load(std::memory_order_acquire); }
  int blockCount() const;  // builds the layout
  int boundBlockCount() const { return bound_.load(); }
  bool fullyBound() const { return laidOut() && boundBlockCount() == blockCount(); }

  // Calls visit(vertex, centers, weights) once for every vertex of the frame bound to a center
  // flagged in `moved` (one flag per center; `movedCenters` lists the same centers), from
  // this thread, in no particular order. A laid out frame binds what is missing and keeps
  // it; otherwise the frame is scanned and nothing is kept. The same vertices and entries
  // either way. Thread-safe.
  using TouchedVisitor = std::function<void(int32_t vertex, std::span<const int32_t> centers,
                                            std::span<const float> weights)>;
  void forEachTouched(std::span<const char> moved, std::span<const int32_t> movedCenters,
                      const TouchedVisitor& visit) const;

  // Binds every block, in parallel. Thread-safe (blocks bound elsewhere are kept).
  void bindAll() const;
  // The blocks that may hold a vertex bound to one of `centers`, ascending (not bound yet).
  std::vector<int32_t> blocksNear(std::span<const int32_t> centers) const;
  // Binds the listed blocks that are not bound yet (serially). Thread-safe.
  void bind(std::span<const int32_t> blocks) const;
  // Appends to `out` the positions i in `block` of its vertices bound to a center flagged in
  // `moved` (one flag per center), the vertices an edit moving those centers changes. Binds
  // only those of them not bound yet: a vertex whose possible nearest centers (by a distance
  // bound) include no flagged one is left as it is. Thread-safe.
  void touchedVertices(int block, std::span<const char> moved, std::vector<int32_t>& out) const;

  // A block's vertices, and the entries of its i-th vertex (which must be bound: by bind,
  // bindAll, or touchedVertices listing it). Blocks exist once the frame is laid out.
  std::span<const int32_t> blockVertices(int block) const {
    return {order_.data() + blockStart_[block],
            static_cast<size_t>(blockStart_[block + 1] - blockStart_[block])};
  }
  std::span<const int32_t> centersOf(int block, int i) const;
  std::span<const float> weightsOf(int block, int i) const;

  // By vertex index: binds the vertex's block when needed (for tests and inspection).
  std::span<const int32_t> centersOf(int vertex) const;
  std::span<const float> weightsOf(int vertex) const;

  // Bytes held: the block layout and the bound blocks' entries.
  size_t memoryBytes() const;

 private:
  struct Block;
  struct Layout;
  // Sorts the vertices into blocks, once (thread-safe).
  void layOut() const;
  // forEachTouched without a layout.
  void scanTouched(std::span<const char> moved, std::span<const int32_t> movedCenters,
                   const TouchedVisitor& visit) const;
  void bindBlock(int block) const;
  // Binds the block's unbound vertices (all, or with `moved` non-empty only those that may
  // be bound to a moved center) and lists the touched ones into `touched` when given.
  void visitBlock(int block, std::span<const char> moved, std::vector<int32_t>* touched) const;
  std::pair<int, int> locate(int vertex) const;  // (block, i) of a vertex

  const Points* vertices_;
  const Points* centers_;
  VertexBinder binder_;
  // The layout, built by layOut().
  mutable std::once_flag layoutOnce_;
  mutable std::atomic<bool> laidOut_{false};
  mutable std::vector<int32_t> order_;       // vertices grouped by block
  mutable std::vector<int32_t> blockStart_;  // per block into order_, + 1
  mutable std::unique_ptr<Layout> layout_;
  mutable std::unique_ptr<Block[]> blocks_;
  mutable std::atomic<int> bound_{0};
  mutable std::once_flag positionsOnce_;
  mutable std::vector<int32_t> positionOf_;  // vertex → index into order_, built on first use
};

}  // namespace tvm
