#include "pipeline/edit/frame_binding.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <mutex>
#include <numeric>
#include <vector>

#include "pipeline/edit/frame_binding_internals.h"
#include "pipeline/edit/frame_scan.h"
#include "pipeline/edit/nearest_in_tiles.h"

namespace tvm {

namespace {

// Block edge in cells of the center grid: small blocks bind little beyond what an edit
// needs, large ones cost less to lay out and to keep. Measured on a 100k-vertex humanoid
// frame and a 72-center stroke (4216 vertices bound to them): edge 2 binds 13.4k vertices,
// 1 binds 8.0k, 0.5 binds 5.8k for 40 % more layout time; smaller gains nothing.
constexpr float kBlockCells = 0.5f;

// Binding work in one block is done in tiles of nearby vertices with one candidate list each:
// blocks with more vertices than this are split into octants (smaller tiles have far fewer
// candidates per vertex, and these have enough vertices to pay for their own list).
constexpr size_t kTileVertices = 32;

// What binding blocks works in besides the blocks, kept by the caller across the blocks of
// one call (a pass over many blocks then costs no fresh memory per block) and released when
// the call returns.
struct BlockScratch {
  std::vector<int32_t> centers;  // maxEntries() per block vertex: this pass's entries
  std::vector<float> weights;
  std::vector<int32_t> fresh;      // the block vertices this pass bound
  std::vector<int8_t> freshCount;  // and their entry counts
  std::vector<int32_t> touched;    // forEachTouched: a block's touched vertices
  TileScratch tiles;
};

struct Block {
  // Guards binding; entries of a bound vertex never change, so they are read without it.
  std::mutex mutex;
  std::atomic<bool> full{false};
  std::vector<int8_t> count;  // per block vertex: its entries, −1 while not bound
  // Per bound block vertex, where its entries are: `count` centers (int32) then as many
  // weights (float), in one of the segments. Each binding pass stores what it bound in one
  // new segment of exactly that size — vertices have 1 to maxEntries() entries (automatic k:
  // ~4 of up to 32), so fixed slots would hold mostly nothing, and segments are never moved,
  // so entries stay where readers found them.
  std::unique_ptr<const std::byte*[]> entries;
  std::vector<std::unique_ptr<std::byte[]>> segments;

  std::span<const int32_t> centersOf(size_t i) const {
    return {reinterpret_cast<const int32_t*>(entries[i]), static_cast<size_t>(count[i])};
  }
  std::span<const float> weightsOf(size_t i) const {
    return {reinterpret_cast<const float*>(entries[i]) + count[i], static_cast<size_t>(count[i])};
  }
};

// The block layout: a coarse grid over the frame's vertices whose occupied cells are the
// blocks, each with the box around its vertices and a reach.
struct Layout {
  Eigen::Vector3f origin;
  float edge = 1;
  int dims[3] = {1, 1, 1};
  std::vector<int32_t> cellBlock;  // per grid cell: its block or −1
  // Per block: the box around its vertices and how far from a vertex in it a bound center
  // can be (the box center's distance to its maxEntries()-th nearest center, plus the half
  // diagonal).
  std::vector<Eigen::Vector3f> lo, hi;
  std::vector<float> reach;
  float maxReach = 0;
  std::atomic<size_t> boundBytes{0};
};

}  // namespace

struct FrameBinding::Impl {
  Impl(const Points& v, const Points& c, const BindingSettings& settings)
      : vertices(&v), centers(&c), binder(c, settings) {}

  // Sorts the vertices into blocks, once (thread-safe).
  void layOut();
  void sortIntoBlocks();
  void measureBlocks();
  int blockCount() const { return static_cast<int>(blockStart.size()) - 1; }
  bool fullyBound() const {
    return laidOut.load(std::memory_order_acquire) && bound.load() == blockCount();
  }
  std::span<const int32_t> blockVertices(int block) const {
    return {order.data() + blockStart[block],
            static_cast<size_t>(blockStart[block + 1] - blockStart[block])};
  }
  std::vector<int32_t> blocksNear(std::span<const int32_t> centers);
  void bindBlock(int block);
  // Binds the block's unbound vertices (all, or with `moved` non-empty only those that may
  // be bound to a moved center) and lists the touched ones into `touched` when given.
  void visitBlock(int block, std::span<const char> moved, std::vector<int32_t>* touched,
                  BlockScratch& scratch);
  // Stores the entries a pass bound (in the scratch) into one new segment of the block.
  void storeFresh(Block& b, const BlockScratch& scratch);
  void forEachTouchedInBlocks(std::span<const char> moved, std::span<const int32_t> movedCenters,
                              const TouchedVisitor& visit);
  std::pair<int, int> locate(int vertex);  // (block, i) of a vertex, its block bound

  const Points* vertices;
  const Points* centers;
  VertexBinder binder;
  // The layout, built by layOut().
  std::once_flag layoutOnce;
  std::atomic<bool> laidOut{false};
  std::vector<int32_t> order;       // vertices grouped by block
  std::vector<int32_t> blockStart;  // per block into order, + 1
  std::unique_ptr<Layout> layout;
  std::unique_ptr<Block[]> blocks;
  std::atomic<int> bound{0};
  std::once_flag positionsOnce;
  std::vector<int32_t> positionOf;  // vertex → index into order, built on first use
};

FrameBinding::FrameBinding(const Points& vertices, const Points& centers,
                           const BindingSettings& settings)
    : impl_(std::make_unique<Impl>(vertices, centers, settings)) {}

FrameBinding::~FrameBinding() = default;

const CenterGrid& FrameBinding::centerGrid() const {
  return impl_->binder.grid();
}

int FrameBinding::vertexCount() const {
  return static_cast<int>(impl_->vertices->rows());
}

bool FrameBinding::laidOut() const {
  return impl_->laidOut.load(std::memory_order_acquire);
}

bool FrameBinding::fullyBound() const {
  return impl_->fullyBound();
}

void FrameBinding::Impl::layOut() {
  std::call_once(layoutOnce, [&] {
    layout = std::make_unique<Layout>();
    sortIntoBlocks();
    measureBlocks();
    laidOut.store(true, std::memory_order_release);
  });
}

// The grid over the vertices' box (coarsened to at most about one cell per 4 vertices) and a
// counting sort of the vertices by cell; the occupied cells become the blocks, in order.
void FrameBinding::Impl::sortIntoBlocks() {
  Layout& l = *layout;
  const Points& v = *vertices;
  const int nv = static_cast<int>(v.rows());
  const Eigen::Vector3f lo = v.colwise().minCoeff().transpose();
  const Eigen::Vector3f hi = v.colwise().maxCoeff().transpose();
  l.origin = lo;
  l.edge = kBlockCells * binder.grid().cellSize();
  auto setDims = [&] {
    for (int a = 0; a < 3; ++a)
      l.dims[a] = std::max(1, static_cast<int>((hi[a] - lo[a]) / l.edge) + 1);
  };
  setDims();
  while (static_cast<double>(l.dims[0]) * l.dims[1] * l.dims[2] > nv / 4.0 + 64) {
    l.edge *= 1.25f;
    setDims();
  }
  const int cells = l.dims[0] * l.dims[1] * l.dims[2];
  std::vector<int32_t> key(nv), count(cells, 0);
  const float inverse = 1.0f / l.edge;
  for (int i = 0; i < nv; ++i) {
    int c[3];
    for (int a = 0; a < 3; ++a)
      c[a] = std::clamp(static_cast<int>((v(i, a) - l.origin[a]) * inverse), 0, l.dims[a] - 1);
    key[i] = c[0] + l.dims[0] * (c[1] + l.dims[1] * c[2]);
    ++count[key[i]];
  }
  l.cellBlock.assign(cells, -1);
  blockStart.push_back(0);
  for (int c = 0; c < cells; ++c)
    if (count[c] > 0) {
      l.cellBlock[c] = static_cast<int32_t>(blockStart.size()) - 1;
      blockStart.push_back(blockStart.back() + count[c]);
    }
  std::vector<int32_t> fill(blockStart.begin(), blockStart.end() - 1);
  order.resize(nv);
  for (int i = 0; i < nv; ++i)
    order[fill[l.cellBlock[key[i]]]++] = i;
  blocks = std::make_unique<Block[]>(blockCount());
}

// Each block's box and reach, in parallel.
void FrameBinding::Impl::measureBlocks() {
  Layout& l = *layout;
  const Points& v = *vertices;
  const int nb = blockCount();
  l.lo.resize(nb);
  l.hi.resize(nb);
  l.reach.resize(nb);
  const int slots = binder.maxEntries();
  // Isolated: a thread waiting here must not pick up a task that needs this same frame.
  tbb::this_task_arena::isolate([&] {
    tbb::parallel_for(tbb::blocked_range<int>(0, nb, 16), [&](const tbb::blocked_range<int>& r) {
      std::vector<int32_t> ids(slots), hint;
      std::vector<float> d2(slots);
      for (int b = r.begin(); b < r.end(); ++b) {
        Eigen::Vector3f blo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
        Eigen::Vector3f bhi = -blo;
        for (int32_t i : blockVertices(b)) {
          blo = blo.cwiseMin(v.row(i).transpose());
          bhi = bhi.cwiseMax(v.row(i).transpose());
        }
        const Eigen::Vector3f mid = 0.5f * (blo + bhi);
        // Consecutive blocks are neighbours: the previous answer bounds the search.
        const int n = binder.grid().nearest(mid.data(), slots, ids.data(), d2.data(), hint);
        hint.assign(ids.begin(), ids.begin() + n);
        l.lo[b] = blo;
        l.hi[b] = bhi;
        l.reach[b] = (std::sqrt(d2[n - 1]) + 0.5f * (bhi - blo).norm()) * kReachMargin;
      }
    });
  });
  for (float r : l.reach)
    l.maxReach = std::max(l.maxReach, r);
}

void FrameBinding::Impl::visitBlock(int block, std::span<const char> moved,
                                    std::vector<int32_t>* touched, BlockScratch& scratch) {
  Block& b = blocks[block];
  const auto vs = blockVertices(block);
  const size_t n = vs.size();
  const int slots = binder.maxEntries();
  auto isTouched = [&](size_t i) {
    for (int32_t c : b.centersOf(i))
      if (moved[c]) return true;
    return false;
  };
  auto listTouched = [&] {
    if (!touched) return;
    for (size_t i = 0; i < n; ++i)
      if (b.count[i] >= 0 && isTouched(i)) touched->push_back(static_cast<int32_t>(i));
  };
  if (b.full.load(std::memory_order_acquire)) {
    listTouched();
    return;
  }
  std::lock_guard lock(b.mutex);
  // Another pass may have completed the block while this one waited: it must not be
  // completed (and counted) twice.
  if (b.full.load(std::memory_order_relaxed)) {
    listTouched();
    return;
  }
  if (b.count.empty()) {
    b.count.assign(n, -1);
    b.entries = std::make_unique_for_overwrite<const std::byte*[]>(n);
    layout->boundBytes += n * (1 + sizeof(const std::byte*));
  }
  // This pass binds into scratch (maxEntries() per vertex), then stores the entries compactly
  // in one segment.
  scratch.centers.resize(n * slots);
  scratch.weights.resize(n * slots);
  scratch.fresh.clear();
  scratch.freshCount.clear();
  const bool all = nearestInTiles(
      *vertices, vs, layout->lo[block], layout->hi[block], moved,
      [&](int32_t i) { return b.count[i] >= 0; },
      [&](int32_t i, const int32_t* ids, const float* d2, int found) {
        scratch.fresh.push_back(i);
        scratch.freshCount.push_back(static_cast<int8_t>(
            binder.weigh(ids, d2, found, scratch.centers.data() + static_cast<size_t>(i) * slots,
                         scratch.weights.data() + static_cast<size_t>(i) * slots)));
      },
      [](const Eigen::Vector3f&, const Eigen::Vector3f&) { return false; },
      [&](TileNearest& tile, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
        tile.prepare(binder.grid(), lo, hi, binder.wanted());
      },
      kTileVertices, scratch.tiles);
  if (!scratch.fresh.empty()) storeFresh(b, scratch);
  listTouched();
  if (all) {
    b.full.store(true, std::memory_order_release);
    ++bound;
  }
}

void FrameBinding::Impl::storeFresh(Block& b, const BlockScratch& scratch) {
  const size_t slots = static_cast<size_t>(binder.maxEntries());
  size_t total = 0;
  for (int8_t c : scratch.freshCount)
    total += static_cast<size_t>(c);
  auto segment = std::make_unique_for_overwrite<std::byte[]>(8 * total);
  std::byte* at = segment.get();
  for (size_t f = 0; f < scratch.fresh.size(); ++f) {
    const size_t i = static_cast<size_t>(scratch.fresh[f]);
    const size_t c = static_cast<size_t>(scratch.freshCount[f]);
    std::memcpy(at, scratch.centers.data() + i * slots, 4 * c);
    std::memcpy(at + 4 * c, scratch.weights.data() + i * slots, 4 * c);
    b.entries[i] = at;
    b.count[i] = scratch.freshCount[f];
    at += 8 * c;
  }
  b.segments.push_back(std::move(segment));
  layout->boundBytes += 8 * total;
}

void FrameBinding::forEachTouched(std::span<const char> moved,
                                  std::span<const int32_t> movedCenters,
                                  const TouchedVisitor& visit) const {
  if (movedCenters.empty()) return;
  if (!laidOut()) {
    scanTouched(*impl_->vertices, *impl_->centers, impl_->binder, moved, movedCenters, visit);
    return;
  }
  impl_->forEachTouchedInBlocks(moved, movedCenters, visit);
}

void FrameBinding::Impl::forEachTouchedInBlocks(std::span<const char> moved,
                                                std::span<const int32_t> movedCenters,
                                                const TouchedVisitor& visit) {
  // When a stroke moved many of a bound frame's centers, walking every block is cheaper than
  // finding the blocks in reach of each moved center.
  std::vector<int32_t> near;
  if (fullyBound() && movedCenters.size() * 16 > static_cast<size_t>(binder.grid().size())) {
    near.resize(blockCount());
    std::iota(near.begin(), near.end(), 0);
  } else {
    near = blocksNear(movedCenters);
  }
  BlockScratch scratch;
  for (int32_t block : near) {
    scratch.touched.clear();
    visitBlock(block, moved, &scratch.touched, scratch);
    const Block& b = blocks[block];
    const auto vs = blockVertices(block);
    for (int32_t i : scratch.touched)
      visit(vs[i], b.centersOf(i), b.weightsOf(i));
  }
}

void FrameBinding::Impl::bindBlock(int block) {
  if (blocks[block].full.load(std::memory_order_acquire)) return;
  BlockScratch scratch;
  visitBlock(block, {}, nullptr, scratch);
}

void FrameBinding::bindAll() const {
  Impl& d = *impl_;
  d.layOut();
  if (d.fullyBound()) return;
  // One scratch per thread for the call, released when it returns.
  tbb::enumerable_thread_specific<BlockScratch> scratch;
  tbb::parallel_for(tbb::blocked_range<int>(0, d.blockCount()),
                    [&](const tbb::blocked_range<int>& r) {
                      BlockScratch& local = scratch.local();
                      for (int b = r.begin(); b < r.end(); ++b)
                        if (!d.blocks[b].full.load(std::memory_order_acquire))
                          d.visitBlock(b, {}, nullptr, local);
                    });
}

std::vector<int32_t> FrameBinding::Impl::blocksNear(std::span<const int32_t> near) {
  layOut();
  const Layout& l = *layout;
  std::vector<int32_t> found;
  std::vector<char> hit(blockCount(), 0);
  const Points& c0 = *centers;
  for (int32_t c : near) {
    const Eigen::Vector3f p = c0.row(c).transpose();
    int from[3], to[3];
    for (int a = 0; a < 3; ++a) {
      from[a] = std::clamp(static_cast<int>(std::floor((p[a] - l.maxReach - l.origin[a]) / l.edge)),
                           0, l.dims[a] - 1);
      to[a] = std::clamp(static_cast<int>(std::floor((p[a] + l.maxReach - l.origin[a]) / l.edge)),
                         0, l.dims[a] - 1);
    }
    for (int z = from[2]; z <= to[2]; ++z)
      for (int y = from[1]; y <= to[1]; ++y)
        for (int x = from[0]; x <= to[0]; ++x) {
          const int32_t b = l.cellBlock[x + l.dims[0] * (y + l.dims[1] * z)];
          if (b < 0 || hit[b]) continue;
          const Eigen::Vector3f gap = (l.lo[b] - p).cwiseMax(p - l.hi[b]).cwiseMax(0.0f);
          if (gap.squaredNorm() > l.reach[b] * l.reach[b]) continue;
          hit[b] = 1;
          found.push_back(b);
        }
  }
  std::sort(found.begin(), found.end());
  return found;
}

std::pair<int, int> FrameBinding::Impl::locate(int vertex) {
  layOut();
  std::call_once(positionsOnce, [&] {
    positionOf.resize(order.size());
    for (size_t j = 0; j < order.size(); ++j)
      positionOf[order[j]] = static_cast<int32_t>(j);
  });
  const int32_t at = positionOf[vertex];
  const int block = static_cast<int>(std::upper_bound(blockStart.begin(), blockStart.end(), at) -
                                     blockStart.begin()) -
                    1;
  bindBlock(block);
  return {block, at - blockStart[block]};
}

std::span<const int32_t> FrameBinding::centersOf(int vertex) const {
  const auto [block, i] = impl_->locate(vertex);
  return impl_->blocks[block].centersOf(static_cast<size_t>(i));
}

std::span<const float> FrameBinding::weightsOf(int vertex) const {
  const auto [block, i] = impl_->locate(vertex);
  return impl_->blocks[block].weightsOf(static_cast<size_t>(i));
}

size_t FrameBinding::memoryBytes() const {
  const Impl& d = *impl_;
  if (!laidOut()) return sizeof(*this) + sizeof(Impl) + d.binder.memoryBytes();
  const Layout& l = *d.layout;
  return 4 * (d.order.size() + d.blockStart.size() + l.cellBlock.size()) +
         static_cast<size_t>(d.blockCount()) * (sizeof(Block) + 7 * sizeof(float)) +
         d.binder.memoryBytes() + l.boundBytes.load();
}

// The blocks, for tests.

int FrameBindingInternals::blockCount() const {
  impl_.layOut();
  return impl_.blockCount();
}

int FrameBindingInternals::boundBlockCount() const {
  return impl_.bound.load();
}

std::vector<int32_t> FrameBindingInternals::blocksNear(std::span<const int32_t> centers) const {
  return impl_.blocksNear(centers);
}

void FrameBindingInternals::bind(std::span<const int32_t> blocks) const {
  for (int32_t b : blocks)
    impl_.bindBlock(b);
}

void FrameBindingInternals::touchedVertices(int block, std::span<const char> moved,
                                            std::vector<int32_t>& out) const {
  BlockScratch scratch;
  impl_.visitBlock(block, moved, &out, scratch);
}

std::span<const int32_t> FrameBindingInternals::blockVertices(int block) const {
  return impl_.blockVertices(block);
}

std::span<const int32_t> FrameBindingInternals::centersOf(int block, int i) const {
  return impl_.blocks[block].centersOf(static_cast<size_t>(i));
}

std::span<const float> FrameBindingInternals::weightsOf(int block, int i) const {
  return impl_.blocks[block].weightsOf(static_cast<size_t>(i));
}

}  // namespace tvm
