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
#include <optional>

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

struct FrameBinding::Layout {
  Eigen::Vector3f origin;
  float edge = 1;
  int dims[3] = {1, 1, 1};
  std::vector<int32_t> cellBlock;  // per grid cell: its block or −1
  // Per block: the box around its vertices and how far from a vertex in it a bound center can
  // be (the box center's distance to its maxEntries()-th nearest center, plus the half diagonal).
  std::vector<Eigen::Vector3f> lo, hi;
  std::vector<float> reach;
  float maxReach = 0;
  std::atomic<size_t> boundBytes{0};
};

FrameBinding::FrameBinding(const Points& vertices, const Points& centers,
                           const BindingSettings& settings)
    : vertices_(&vertices), centers_(&centers), binder_(centers, settings) {}

int FrameBinding::blockCount() const {
  layOut();
  return static_cast<int>(blockStart_.size()) - 1;
}

void FrameBinding::layOut() const {
  std::call_once(layoutOnce_, [&] {
    layout_ = std::make_unique<Layout>();
    const Points& vertices = *vertices_;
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
        c[a] = std::clamp(static_cast<int>((vertices(v, a) - l.origin[a]) * inverse), 0,
                          l.dims[a] - 1);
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
    const int nb = static_cast<int>(blockStart_.size()) - 1;
    fill.assign(blockStart_.begin(), blockStart_.end() - 1);
    order_.resize(nv);
    for (int v = 0; v < nv; ++v)
      order_[fill[l.cellBlock[key[v]]]++] = v;
    blocks_ = std::make_unique<Block[]>(nb);

    l.lo.resize(nb);
    l.hi.resize(nb);
    l.reach.resize(nb);
    const int slots = binder_.maxEntries();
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
    laidOut_.store(true, std::memory_order_release);
  });
}

FrameBinding::~FrameBinding() = default;

namespace {

// Binding work in one block is done in tiles of nearby vertices with one candidate list each:
// blocks with more vertices than this are split into octants (smaller tiles have far fewer
// candidates per vertex, and these have enough vertices to pay for their own list).
constexpr size_t kTileVertices = 32;

// Finds the nearest centers of the listed vertices (positions in `vertices` of frame vertices,
// inside the box [lo, hi]) in tiles, skipping those `skip(i)` names. With `moved` non-empty,
// a vertex none of whose possible nearest centers is flagged (by a distance bound) is left
// out too: an edit moving only those centers leaves it where it is. For every other one
// calls found(i, ids, squaredDistances, count) with its nearest as the tile prepared. Returns
// whether none was left out for being out of reach. `unreached(lo, hi)` may prove a whole
// tile (its box) out of reach before its candidates are gathered; prepare(tile, lo, hi)
// gathers them. More than `tileVertices` vertices are split into octants of [lo, hi].
template <class Skip, class Found, class Unreached, class Prepare>
bool nearestInTiles(const Points& frame, std::span<const int32_t> vertices,
                    const Eigen::Vector3f& lo, const Eigen::Vector3f& hi,
                    std::span<const char> moved, Skip&& skip, Found&& found, Unreached&& unreached,
                    Prepare&& prepare, size_t tileVertices) {
  const size_t n = vertices.size();
  // The vertices in tiles: all of them, or by octant of the box.
  thread_local std::array<std::vector<int32_t>, 8> tiles;
  for (std::vector<int32_t>& t : tiles)
    t.clear();
  const bool split = n > tileVertices;
  if (!split) {
    tiles[0].resize(n);
    std::iota(tiles[0].begin(), tiles[0].end(), 0);
  } else {
    const Eigen::Vector3f mid = 0.5f * (lo + hi);
    for (size_t i = 0; i < n; ++i) {
      const float* p = frame.row(vertices[i]).data();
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
    bool any = false;
    Eigen::Vector3f tlo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
    Eigen::Vector3f thi = -tlo;
    for (int32_t i : part) {
      if (skip(i)) continue;
      any = true;
      tlo = tlo.cwiseMin(frame.row(vertices[i]).transpose());
      thi = thi.cwiseMax(frame.row(vertices[i]).transpose());
    }
    if (!any) continue;
    if (!moved.empty() && unreached(tlo, thi)) {
      all = false;
      continue;
    }
    // The tile's box is the one around the vertices it binds: the tighter, the fewer
    // candidates.
    prepare(tile, tlo, thi);
    if (!moved.empty()) tile.flaggedSlots(moved, movedSlots);
    for (int32_t i : part) {
      if (skip(i)) continue;
      const float* p = frame.row(vertices[i]).data();
      if (!moved.empty() && !tile.mayReach(p, movedSlots)) {
        all = false;
        continue;
      }
      found(i, ids.data(), d2.data(), tile.nearest(p, ids.data(), d2.data()));
    }
  }
  return all;
}

// Edge of the cells a scan without layout groups vertices by, in cells of the center grid
// (measured on 100k-vertex humanoid frames, see bench_edit's scale run).
constexpr float kScanCells = 0.5f;
// Up to this many moved centers a cell's nearest one is found by brute force, beyond by a
// grid over them.
constexpr size_t kFewMoved = 128;
// Cells a side of the super-cells whose distance bound spares far cells a search each.
constexpr int kSuperCells = 4;

}  // namespace

void FrameBinding::visitBlock(int block, std::span<const char> moved,
                              std::vector<int32_t>* touched) const {
  Block& b = blocks_[block];
  const auto vertices = blockVertices(block);
  const size_t n = vertices.size();
  const int slots = binder_.maxEntries();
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
  // This pass binds into scratch (maxEntries() per vertex, reused: no fresh memory), then stores
  // the entries compactly in one segment.
  thread_local std::vector<int32_t> scratchCenters, fresh;
  thread_local std::vector<float> scratchWeights;
  thread_local std::vector<int8_t> freshCount;
  scratchCenters.resize(n * slots);
  scratchWeights.resize(n * slots);
  fresh.clear();
  freshCount.clear();
  const bool all = nearestInTiles(
      *vertices_, vertices, layout_->lo[block], layout_->hi[block], moved,
      [&](int32_t i) { return b.count[i] >= 0; },
      [&](int32_t i, const int32_t* ids, const float* d2, int found) {
        fresh.push_back(i);
        freshCount.push_back(static_cast<int8_t>(
            binder_.weigh(ids, d2, found, scratchCenters.data() + static_cast<size_t>(i) * slots,
                          scratchWeights.data() + static_cast<size_t>(i) * slots)));
      },
      [](const Eigen::Vector3f&, const Eigen::Vector3f&) { return false; },
      [&](TileNearest& tile, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
        tile.prepare(binder_.grid(), lo, hi, binder_.wanted());
      },
      kTileVertices);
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

void FrameBinding::forEachTouched(std::span<const char> moved,
                                  std::span<const int32_t> movedCenters,
                                  const TouchedVisitor& visit) const {
  if (movedCenters.empty()) return;
  if (!laidOut()) {
    scanTouched(moved, movedCenters, visit);
    return;
  }
  // When a stroke moved many of a bound frame's centers, walking every block is cheaper than
  // finding the blocks in reach of each moved center.
  std::vector<int32_t> blocks;
  if (fullyBound() && movedCenters.size() * 16 > static_cast<size_t>(binder_.grid().size())) {
    blocks.resize(blockCount());
    std::iota(blocks.begin(), blocks.end(), 0);
  } else {
    blocks = blocksNear(movedCenters);
  }
  thread_local std::vector<int32_t> inBlock;
  for (int32_t block : blocks) {
    inBlock.clear();
    touchedVertices(block, moved, inBlock);
    const Block& b = blocks_[block];
    const auto vertices = blockVertices(block);
    for (int32_t i : inBlock)
      visit(vertices[i], b.centersOf(i), b.weightsOf(i));
  }
}

void FrameBinding::scanTouched(std::span<const char> moved, std::span<const int32_t> movedCenters,
                               const TouchedVisitor& visit) const {
  const Points& frame = *vertices_;
  const Points& centers = *centers_;
  const CenterGrid& grid = binder_.grid();
  const int nv = static_cast<int>(frame.rows());
  // Cells over the centers' box; vertices beyond it fall into the border cells, and every
  // bound below uses the box of the vertices actually in a cell.
  const Eigen::Vector3f origin = centers.colwise().minCoeff().transpose();
  const Eigen::Vector3f extent = centers.colwise().maxCoeff().transpose() - origin;
  float edge = kScanCells * grid.cellSize();
  int dims[3];
  auto setDims = [&] {
    for (int a = 0; a < 3; ++a)
      dims[a] = std::max(1, static_cast<int>(extent[a] / edge) + 1);
  };
  setDims();
  while (static_cast<double>(dims[0]) * dims[1] * dims[2] > nv / 8.0 + 64) {
    edge *= 1.25f;
    setDims();
  }
  const int cells = dims[0] * dims[1] * dims[2];
  const float inverse = 1.0f / edge;

  // Pass 1: each vertex's cell, and each cell's count and box. Scratch reused per thread: a
  // scan must not cost fresh memory.
  thread_local std::vector<int32_t> key, count, start;
  thread_local std::vector<Eigen::Vector3f> cellLo, cellHi;
  thread_local std::vector<float> cellD;  // hot cells: D below
  key.resize(nv);
  count.assign(cells, 0);
  cellLo.assign(cells, Eigen::Vector3f::Constant(std::numeric_limits<float>::max()));
  cellHi.assign(cells, Eigen::Vector3f::Constant(-std::numeric_limits<float>::max()));
  cellD.resize(cells);
  for (int v = 0; v < nv; ++v) {
    const float* p = frame.row(v).data();
    int c[3];
    for (int a = 0; a < 3; ++a)
      c[a] = std::clamp(static_cast<int>((p[a] - origin[a]) * inverse), 0, dims[a] - 1);
    const int32_t k = c[0] + dims[0] * (c[1] + dims[1] * c[2]);
    key[v] = k;
    ++count[k];
    const Eigen::Vector3f q(p[0], p[1], p[2]);
    cellLo[k] = cellLo[k].cwiseMin(q);
    cellHi[k] = cellHi[k].cwiseMax(q);
  }

  // A cell is hot when a moved center may be among the maxEntries() nearest of a vertex in it:
  // with m the middle of its vertices' box, h its half diagonal and D the distance from m to
  // its maxEntries()-th nearest center, every vertex q of it has them within D + h, so a center
  // farther than D + 2h from m is never among q's. Cold cells' vertices keep their positions.
  // D is a distance to a point set, so |D(m) − D(m')| ≤ |m − m'|: the last computed D bounds
  // it, and a cell far from every moved center is cold without a search of its own.
  const int slots = binder_.maxEntries();
  std::array<int32_t, TileNearest::kMaxK> ids;
  std::array<float, TileNearest::kMaxK> d2;
  thread_local std::vector<int32_t> hint;
  hint.clear();
  // The nearest moved center: bounded from below by the moved centers' box, found by brute
  // force (few) or a grid over them (many).
  Eigen::Vector3f movedLo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  Eigen::Vector3f movedHi = -movedLo;
  thread_local std::vector<float> mx, my, mz;
  mx.clear(), my.clear(), mz.clear();
  for (int32_t c : movedCenters) {
    const Eigen::Vector3f p = centers.row(c).transpose();
    movedLo = movedLo.cwiseMin(p);
    movedHi = movedHi.cwiseMax(p);
    mx.push_back(p.x()), my.push_back(p.y()), mz.push_back(p.z());
  }
  std::optional<CenterGrid> movedGrid;
  if (movedCenters.size() > kFewMoved) {
    Points positions(static_cast<Eigen::Index>(movedCenters.size()), 3);
    for (size_t i = 0; i < movedCenters.size(); ++i)
      positions.row(static_cast<Eigen::Index>(i)) = centers.row(movedCenters[i]);
    movedGrid.emplace(positions);
  }
  auto awayFromMoved = [&](const Eigen::Vector3f& m) {
    return (movedLo - m).cwiseMax(m - movedHi).cwiseMax(0.0f).norm();
  };
  auto nearestMoved = [&](const Eigen::Vector3f& m) {
    float best = std::numeric_limits<float>::max();
    if (movedGrid) {
      int32_t id;
      movedGrid->nearest(m.data(), 1, &id, &best);
    } else {
      const size_t n = mx.size();
      for (size_t i = 0; i < n; ++i) {
        const float dx = mx[i] - m.x(), dy = my[i] - m.y(), dz = mz[i] - m.z();
        best = std::min(best, dx * dx + dy * dy + dz * dz);
      }
    }
    return std::sqrt(best);
  };
  // D's bounds, cheapest first: the last computed D moved here; D at the middle of the
  // cell's super-cell (kSuperCells cells a side, computed once when first needed) moved here.
  const int superDims[3] = {(dims[0] + kSuperCells - 1) / kSuperCells,
                            (dims[1] + kSuperCells - 1) / kSuperCells,
                            (dims[2] + kSuperCells - 1) / kSuperCells};
  thread_local std::vector<float> superD;
  superD.assign(static_cast<size_t>(superDims[0]) * superDims[1] * superDims[2], -1.0f);
  auto distanceD = [&](const Eigen::Vector3f& m) {
    // Consecutive queries are mostly neighbours: the previous answer bounds the search.
    const int n = grid.nearest(m.data(), slots, ids.data(), d2.data(), hint);
    hint.assign(ids.begin(), ids.begin() + n);
    return std::sqrt(d2[n - 1]);
  };
  Eigen::Vector3f lastMid = Eigen::Vector3f::Zero();
  float lastD = std::numeric_limits<float>::infinity();
  start.assign(cells + 1, -1);
  int hotVertices = 0;
  for (int z = 0; z < dims[2]; ++z)
    for (int y = 0; y < dims[1]; ++y)
      for (int x = 0; x < dims[0]; ++x) {
        const int k = x + dims[0] * (y + dims[1] * z);
        if (count[k] == 0) continue;
        const Eigen::Vector3f mid = 0.5f * (cellLo[k] + cellHi[k]);
        const float twoH = (cellHi[k] - cellLo[k]).norm();
        // Cold when the nearest moved center is farther than D + 2h, D by any upper bound.
        auto cold = [&](float moved, float d) { return moved > (d + twoH) * kReachMargin; };
        const float low = awayFromMoved(mid);
        const float chained = lastD + (mid - lastMid).norm();
        if (cold(low, chained)) continue;
        const int sx = x / kSuperCells, sy = y / kSuperCells, sz = z / kSuperCells;
        const Eigen::Vector3f superMid =
            origin +
            edge * (kSuperCells * Eigen::Vector3f(static_cast<float>(sx), static_cast<float>(sy),
                                                  static_cast<float>(sz)) +
                    Eigen::Vector3f::Constant(0.5f * kSuperCells));
        float& atSuper = superD[sx + superDims[0] * (sy + superDims[1] * sz)];
        if (atSuper < 0) atSuper = distanceD(superMid);
        const float bound = std::min(chained, atSuper + (mid - superMid).norm());
        if (cold(low, bound)) continue;
        const float g = nearestMoved(mid);
        if (cold(g, bound)) continue;
        lastMid = mid;
        lastD = distanceD(mid);
        cellD[k] = lastD;
        if (cold(g, lastD)) continue;
        start[k] = hotVertices;
        hotVertices += count[k];
      }
  if (hotVertices == 0) return;

  // Pass 2: the hot cells' vertices, grouped by cell; then each cell bound in tiles.
  thread_local std::vector<int32_t> gathered, fill;
  gathered.resize(hotVertices);
  fill.assign(start.begin(), start.end());
  for (int v = 0; v < nv; ++v)
    if (const int32_t at = fill[key[v]]; at >= 0) {
      gathered[at] = v;
      ++fill[key[v]];
    }
  std::array<int32_t, TileNearest::kMaxK> entryCenters;
  std::array<float, TileNearest::kMaxK> entryWeights;
  for (int k = 0; k < cells; ++k) {
    if (start[k] < 0) continue;
    const std::span<const int32_t> vertices(gathered.data() + start[k],
                                            static_cast<size_t>(count[k]));
    nearestInTiles(
        frame, vertices, cellLo[k], cellHi[k], moved, [](int32_t) { return false; },
        [&](int32_t i, const int32_t* nearest, const float* distances, int found) {
          const int c =
              binder_.weigh(nearest, distances, found, entryCenters.data(), entryWeights.data());
          for (int j = 0; j < c; ++j)
            if (moved[entryCenters[j]]) {
              visit(vertices[i], std::span(entryCenters.data(), static_cast<size_t>(c)),
                    std::span(entryWeights.data(), static_cast<size_t>(c)));
              break;
            }
        },
        // A tile is out of reach by the cell's bound, moved to the tile's own middle.
        [&, cellMid = Eigen::Vector3f(0.5f * (cellLo[k] + cellHi[k])), d = cellD[k]](
            const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
          const Eigen::Vector3f mid = 0.5f * (lo + hi);
          const float reach = (d + (mid - cellMid).norm() + (hi - lo).norm()) * kReachMargin;
          return awayFromMoved(mid) > reach || nearestMoved(mid) > reach;
        },
        [&](TileNearest& tile, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
          tile.prepare(grid, lo, hi, binder_.wanted());
        },
        // Whole cells are tiles: candidates gathered once per cell cost less than the
        // tighter lists of octants save (measured: −10 % commit time at 100k vertices).
        std::numeric_limits<size_t>::max());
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
  layOut();
  if (fullyBound()) return;
  tbb::parallel_for(0, blockCount(), [&](int b) { bindBlock(b); });
}

void FrameBinding::bind(std::span<const int32_t> blocks) const {
  for (int32_t b : blocks)
    bindBlock(b);
}

std::vector<int32_t> FrameBinding::blocksNear(std::span<const int32_t> centers) const {
  layOut();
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
  layOut();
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
  if (!laidOut()) return sizeof(*this) + binder_.memoryBytes();
  const Layout& l = *layout_;
  return 4 * (order_.size() + blockStart_.size() + l.cellBlock.size()) +
         static_cast<size_t>(blockCount()) * (sizeof(Block) + 7 * sizeof(float)) +
         binder_.memoryBytes() + l.boundBytes.load();
}

}  // namespace tvm
