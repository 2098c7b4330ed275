#include "pipeline/edit/frame_binding.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <numeric>

#include "pipeline/edit/tile_nearest.h"

namespace tvm {
namespace {

// Block edge in cells of the center grid: small blocks bind little beyond what an edit
// needs, large ones cost less to lay out and to keep. Measured on a 100k-vertex humanoid
// frame and a 72-center stroke (4216 vertices bound to them): edge 2 binds 13.4k vertices,
// 1 binds 8.0k, 0.5 binds 5.8k for 40 % more layout time; smaller gains nothing.
constexpr float kBlockCells = 0.5f;
// Reaches are trusted with this relative margin, so rounding never drops a block.
constexpr float kReachMargin = 1.0f + 1e-4f;

}  // namespace

struct FrameBinding::Block {
  // Guards binding; entries of a bound vertex never change, so they are read without it.
  std::mutex mutex;
  std::atomic<bool> full{false};
  std::vector<int8_t> count;  // per block vertex: its entries, −1 while not bound
  // Per bound block vertex, where its entries are: `count` centers (int32) then as many
  // weights (float), in one of the segments. Each binding pass stores what it bound in one
  // new segment of exactly that size — vertices have 1 to slots() entries (automatic k:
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

struct FrameBinding::Layout {
  Eigen::Vector3f origin;
  float edge = 1;
  int dims[3] = {1, 1, 1};
  std::vector<int32_t> cellBlock;  // per grid cell: its block or −1
  // Per block: the box around its vertices and how far from a vertex in it a bound center can
  // be (the box center's distance to its slots()-th nearest center, plus the half diagonal).
  std::vector<Eigen::Vector3f> lo, hi;
  std::vector<float> reach;
  float maxReach = 0;
  std::atomic<size_t> boundBytes{0};
};

FrameBinding::FrameBinding(const Points& vertices, const Points& centers,
                           const BindingSettings& settings)
    : vertices_(&vertices),
      centers_(&centers),
      binder_(centers, settings),
      layout_(std::make_unique<Layout>()) {
  Layout& l = *layout_;
  const int nv = static_cast<int>(vertices.rows());
  const Eigen::Vector3f lo = vertices.colwise().minCoeff().transpose();
  const Eigen::Vector3f hi = vertices.colwise().maxCoeff().transpose();
  l.origin = lo;
  l.edge = kBlockCells * binder_.grid().cellSize();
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

  // Counting sort of the vertices by cell; the occupied cells become the blocks, in order.
  // Scratch reused per thread: fresh memory costs a page fault per 4 KiB, which on this
  // kind of machine is dearer than the sort itself.
  thread_local std::vector<int32_t> key, count, fill;
  key.resize(nv);
  count.assign(cells, 0);
  const float inverse = 1.0f / l.edge;
  for (int v = 0; v < nv; ++v) {
    int c[3];
    for (int a = 0; a < 3; ++a)
      c[a] =
          std::clamp(static_cast<int>((vertices(v, a) - l.origin[a]) * inverse), 0, l.dims[a] - 1);
    key[v] = c[0] + l.dims[0] * (c[1] + l.dims[1] * c[2]);
    ++count[key[v]];
  }
  l.cellBlock.assign(cells, -1);
  blockStart_.push_back(0);
  for (int c = 0; c < cells; ++c)
    if (count[c] > 0) {
      l.cellBlock[c] = static_cast<int32_t>(blockStart_.size()) - 1;
      blockStart_.push_back(blockStart_.back() + count[c]);
    }
  const int nb = blockCount();
  fill.assign(blockStart_.begin(), blockStart_.end() - 1);
  order_.resize(nv);
  for (int v = 0; v < nv; ++v)
    order_[fill[l.cellBlock[key[v]]]++] = v;
  blocks_ = std::make_unique<Block[]>(nb);

  l.lo.resize(nb);
  l.hi.resize(nb);
  l.reach.resize(nb);
  const int slots = binder_.slots();
  // Isolated: a thread waiting here must not pick up a task that needs this same frame.
  tbb::this_task_arena::isolate([&] {
    tbb::parallel_for(tbb::blocked_range<int>(0, nb, 16), [&](const tbb::blocked_range<int>& r) {
      std::vector<int32_t> ids(slots), hint;
      std::vector<float> d2(slots);
      for (int b = r.begin(); b < r.end(); ++b) {
        Eigen::Vector3f blo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
        Eigen::Vector3f bhi = -blo;
        for (int32_t v : blockVertices(b)) {
          blo = blo.cwiseMin(vertices.row(v).transpose());
          bhi = bhi.cwiseMax(vertices.row(v).transpose());
        }
        const Eigen::Vector3f mid = 0.5f * (blo + bhi);
        // Consecutive blocks are neighbours: the previous answer bounds the search.
        const int n = binder_.grid().nearest(mid.data(), slots, ids.data(), d2.data(), hint);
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

FrameBinding::~FrameBinding() = default;

namespace {

// Binding work in one block is done in tiles of nearby vertices with one candidate list each:
// blocks with more vertices than this are split into octants (smaller tiles have far fewer
// candidates per vertex, and these have enough vertices to pay for their own list).
constexpr size_t kTileVertices = 32;

}  // namespace

void FrameBinding::visitBlock(int block, std::span<const char> moved,
                              std::vector<int32_t>* touched) const {
  Block& b = blocks_[block];
  const auto vertices = blockVertices(block);
  const size_t n = vertices.size();
  const int slots = binder_.slots();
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
  if (b.count.empty()) {
    b.count.assign(n, -1);
    b.entries = std::make_unique_for_overwrite<const std::byte*[]>(n);
    layout_->boundBytes += n * (1 + sizeof(const std::byte*));
  }
  // This pass binds into scratch (slots() per vertex, reused: no fresh memory), then stores
  // the entries compactly in one segment.
  thread_local std::vector<int32_t> scratchCenters, fresh;
  thread_local std::vector<float> scratchWeights;
  thread_local std::vector<int8_t> freshCount;
  scratchCenters.resize(n * slots);
  scratchWeights.resize(n * slots);
  fresh.clear();
  freshCount.clear();
  // The block's vertices in tiles: all of them, or by octant of the block's box.
  const Layout& l = *layout_;
  thread_local std::array<std::vector<int32_t>, 8> tiles;
  for (std::vector<int32_t>& t : tiles)
    t.clear();
  if (n <= kTileVertices) {
    tiles[0].resize(n);
    std::iota(tiles[0].begin(), tiles[0].end(), 0);
  } else {
    const Eigen::Vector3f mid = 0.5f * (l.lo[block] + l.hi[block]);
    for (size_t i = 0; i < n; ++i) {
      const float* p = vertices_->row(vertices[i]).data();
      tiles[(p[0] > mid.x()) | (p[1] > mid.y()) << 1 | (p[2] > mid.z()) << 2].push_back(
          static_cast<int32_t>(i));
    }
  }
  thread_local TileNearest tile;
  thread_local std::vector<int32_t> movedSlots;
  std::array<int32_t, TileNearest::kMaxK> ids;
  std::array<float, TileNearest::kMaxK> d2;
  bool all = true;
  for (const std::vector<int32_t>& part : tiles) {
    bool anyUnbound = false;
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
    Eigen::Vector3f hi = -lo;
    for (int32_t i : part) {
      if (b.count[i] >= 0) continue;
      anyUnbound = true;
      lo = lo.cwiseMin(vertices_->row(vertices[i]).transpose());
      hi = hi.cwiseMax(vertices_->row(vertices[i]).transpose());
    }
    if (anyUnbound) {
      // The tile's box is the one around its unbound vertices: the tighter, the fewer
      // candidates.
      tile.prepare(binder_.grid(), lo, hi, binder_.wanted());
      if (!moved.empty()) tile.flaggedSlots(moved, movedSlots);
    }
    for (int32_t i : part) {
      if (b.count[i] >= 0) continue;
      const float* p = vertices_->row(vertices[i]).data();
      // A vertex none of whose possible neighbours moved keeps its position: it needs no
      // binding for this edit (and gets one when an edit or bindAll reaches it).
      if (!moved.empty() && !tile.mayReach(p, movedSlots)) {
        all = false;
        continue;
      }
      const int found = tile.nearest(p, ids.data(), d2.data());
      fresh.push_back(i);
      freshCount.push_back(static_cast<int8_t>(binder_.weigh(
          ids.data(), d2.data(), found, scratchCenters.data() + static_cast<size_t>(i) * slots,
          scratchWeights.data() + static_cast<size_t>(i) * slots)));
    }
  }
  if (!fresh.empty()) {
    size_t total = 0;
    for (int8_t c : freshCount)
      total += static_cast<size_t>(c);
    auto segment = std::make_unique_for_overwrite<std::byte[]>(8 * total);
    std::byte* at = segment.get();
    for (size_t f = 0; f < fresh.size(); ++f) {
      const size_t i = static_cast<size_t>(fresh[f]), c = static_cast<size_t>(freshCount[f]);
      std::memcpy(at, scratchCenters.data() + i * slots, 4 * c);
      std::memcpy(at + 4 * c, scratchWeights.data() + i * slots, 4 * c);
      b.entries[i] = at;
      b.count[i] = freshCount[f];
      at += 8 * c;
    }
    b.segments.push_back(std::move(segment));
    layout_->boundBytes += 8 * total;
  }
  listTouched();
  if (all) {
    b.full.store(true, std::memory_order_release);
    ++bound_;
  }
}

void FrameBinding::bindBlock(int block) const {
  if (!blocks_[block].full.load(std::memory_order_acquire)) visitBlock(block, {}, nullptr);
}

void FrameBinding::touchedVertices(int block, std::span<const char> moved,
                                   std::vector<int32_t>& out) const {
  visitBlock(block, moved, &out);
}

void FrameBinding::bindAll() const {
  if (fullyBound()) return;
  tbb::parallel_for(0, blockCount(), [&](int b) { bindBlock(b); });
}

void FrameBinding::bind(std::span<const int32_t> blocks) const {
  for (int32_t b : blocks)
    bindBlock(b);
}

std::vector<int32_t> FrameBinding::blocksNear(std::span<const int32_t> centers) const {
  const Layout& l = *layout_;
  std::vector<int32_t> found;
  std::vector<char> hit(blockCount(), 0);
  const Points& c0 = *centers_;
  for (int32_t c : centers) {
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

std::span<const int32_t> FrameBinding::centersOf(int block, int i) const {
  return blocks_[block].centersOf(static_cast<size_t>(i));
}

std::span<const float> FrameBinding::weightsOf(int block, int i) const {
  return blocks_[block].weightsOf(static_cast<size_t>(i));
}

std::pair<int, int> FrameBinding::locate(int vertex) const {
  std::call_once(positionsOnce_, [&] {
    positionOf_.resize(order_.size());
    for (size_t j = 0; j < order_.size(); ++j)
      positionOf_[order_[j]] = static_cast<int32_t>(j);
  });
  const int32_t at = positionOf_[vertex];
  const int block = static_cast<int>(std::upper_bound(blockStart_.begin(), blockStart_.end(), at) -
                                     blockStart_.begin()) -
                    1;
  bindBlock(block);
  return {block, at - blockStart_[block]};
}

std::span<const int32_t> FrameBinding::centersOf(int vertex) const {
  const auto [block, i] = locate(vertex);
  return centersOf(block, i);
}

std::span<const float> FrameBinding::weightsOf(int vertex) const {
  const auto [block, i] = locate(vertex);
  return weightsOf(block, i);
}

size_t FrameBinding::memoryBytes() const {
  const Layout& l = *layout_;
  return 4 * (order_.size() + blockStart_.size() + l.cellBlock.size()) +
         static_cast<size_t>(blockCount()) * (sizeof(Block) + 7 * sizeof(float)) +
         binder_.memoryBytes() + l.boundBytes.load();
}

}  // namespace tvm
