#include "pipeline/edit/frame_scan.h"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "pipeline/edit/nearest_in_tiles.h"

namespace tvm {

namespace {

// Edge of the cells a scan groups vertices by, in cells of the center grid (measured on
// 100k-vertex humanoid frames, see bench_edit's scale run).
constexpr float kScanCells = 0.5f;
// Up to this many moved centers a cell's nearest one is found by brute force, beyond by a
// grid over them.
constexpr size_t kFewMoved = 128;
// Cells a side of the super-cells whose distance bound spares far cells a search each.
constexpr int kSuperCells = 4;

// The cells a scan counts the vertices into: over the centers' box, coarsened until there are
// at most about one per 8 vertices. Vertices beyond the box fall into the border cells, and
// every bound uses the box of the vertices actually in a cell.
struct ScanCells {
  Eigen::Vector3f origin;
  float edge = 1;
  int dims[3] = {1, 1, 1};

  ScanCells(const Points& centers, float centerCellSize, int vertexCount) {
    origin = centers.colwise().minCoeff().transpose();
    const Eigen::Vector3f extent = centers.colwise().maxCoeff().transpose() - origin;
    edge = kScanCells * centerCellSize;
    auto setDims = [&] {
      for (int a = 0; a < 3; ++a)
        dims[a] = std::max(1, static_cast<int>(extent[a] / edge) + 1);
    };
    setDims();
    while (static_cast<double>(dims[0]) * dims[1] * dims[2] > vertexCount / 8.0 + 64) {
      edge *= 1.25f;
      setDims();
    }
  }
  int count() const { return dims[0] * dims[1] * dims[2]; }
  int at(int x, int y, int z) const { return x + dims[0] * (y + dims[1] * z); }
};

// Everything one scan works in, in one place: allocated as the scan needs it and released
// when it returns, so nothing outlives an edit.
struct ScanScratch {
  std::vector<int32_t> cellOf;          // per vertex: its cell
  std::vector<int32_t> count;           // per cell: its vertices
  std::vector<Eigen::Vector3f> lo, hi;  // per cell: the box around its vertices
  std::vector<float> reach;             // per hot cell: D at its middle (markHotCells)
  std::vector<float> superReach;        // per super-cell: D at its middle, −1 until needed
  std::vector<int32_t> start;           // per cell + 1: a hot cell's first in `gathered`, −1
  std::vector<int32_t> fill;            // per cell + 1: the next free place in `gathered`
  std::vector<int32_t> gathered;        // the hot cells' vertices, grouped by cell
  TileScratch tiles;
};

// Pass 1: each vertex's cell, and each cell's count and box.
void countIntoCells(const Points& frame, const ScanCells& cells, ScanScratch& s) {
  const int nv = static_cast<int>(frame.rows());
  const int n = cells.count();
  const float inverse = 1.0f / cells.edge;
  s.cellOf.resize(nv);
  s.count.assign(n, 0);
  s.lo.assign(n, Eigen::Vector3f::Constant(std::numeric_limits<float>::max()));
  s.hi.assign(n, Eigen::Vector3f::Constant(-std::numeric_limits<float>::max()));
  for (int v = 0; v < nv; ++v) {
    const float* p = frame.row(v).data();
    int c[3];
    for (int a = 0; a < 3; ++a)
      c[a] = std::clamp(static_cast<int>((p[a] - cells.origin[a]) * inverse), 0, cells.dims[a] - 1);
    const int32_t k = cells.at(c[0], c[1], c[2]);
    s.cellOf[v] = k;
    ++s.count[k];
    const Eigen::Vector3f q(p[0], p[1], p[2]);
    s.lo[k] = s.lo[k].cwiseMin(q);
    s.hi[k] = s.hi[k].cwiseMax(q);
  }
}

// The moved centers, for the distance from a point to the nearest of them: bounded from below
// by their box (cheap), found exactly by brute force (few) or a grid over them (many).
class MovedCenters {
 public:
  MovedCenters(const Points& centers, std::span<const int32_t> moved) {
    lo_ = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
    hi_ = -lo_;
    for (int32_t c : moved) {
      const Eigen::Vector3f p = centers.row(c).transpose();
      lo_ = lo_.cwiseMin(p);
      hi_ = hi_.cwiseMax(p);
    }
    if (moved.size() > kFewMoved) {
      Points positions(static_cast<Eigen::Index>(moved.size()), 3);
      for (size_t i = 0; i < moved.size(); ++i)
        positions.row(static_cast<Eigen::Index>(i)) = centers.row(moved[i]);
      grid_.emplace(positions);
      return;
    }
    for (int32_t c : moved) {
      x_.push_back(centers(c, 0));
      y_.push_back(centers(c, 1));
      z_.push_back(centers(c, 2));
    }
  }
  // At most the distance from m to the nearest moved center.
  float boxDistance(const Eigen::Vector3f& m) const {
    return (lo_ - m).cwiseMax(m - hi_).cwiseMax(0.0f).norm();
  }
  float nearestDistance(const Eigen::Vector3f& m) const {
    float best = std::numeric_limits<float>::max();
    if (grid_) {
      int32_t id;
      grid_->nearest(m.data(), 1, &id, &best);
    } else {
      const size_t n = x_.size();
      for (size_t i = 0; i < n; ++i) {
        const float dx = x_[i] - m.x(), dy = y_[i] - m.y(), dz = z_[i] - m.z();
        best = std::min(best, dx * dx + dy * dy + dz * dz);
      }
    }
    return std::sqrt(best);
  }
  // Whether a moved center may be within `reach` of m.
  bool mayBeWithin(const Eigen::Vector3f& m, float reach) const {
    return !(boxDistance(m) > reach || nearestDistance(m) > reach);
  }

 private:
  Eigen::Vector3f lo_, hi_;
  std::vector<float> x_, y_, z_;    // few: their coordinates
  std::optional<CenterGrid> grid_;  // many
};

// D(m), the distance from m to its maxEntries()-th nearest center: every center bound to a
// vertex q is within D(m) + |q − m| of it. Consecutive queries are mostly neighbours, so the
// previous answer bounds the search.
class ReachAt {
 public:
  explicit ReachAt(const VertexBinder& binder) : grid_(binder.grid()), k_(binder.maxEntries()) {}
  float operator()(const Eigen::Vector3f& m) {
    const int n = grid_.nearest(m.data(), k_, ids_.data(), d2_.data(), hint_);
    hint_.assign(ids_.begin(), ids_.begin() + n);
    return std::sqrt(d2_[n - 1]);
  }

 private:
  const CenterGrid& grid_;
  int k_;
  std::array<int32_t, TileNearest::kMaxK> ids_;
  std::array<float, TileNearest::kMaxK> d2_;
  std::vector<int32_t> hint_;
};

// A cell is hot when a moved center may be among the maxEntries() nearest of a vertex in it:
// with m the middle of its vertices' box, h its half diagonal and D = D(m), every vertex q of
// it has them within D + h, so a center farther than D + 2h from m is never among q's. Cold
// cells' vertices keep their positions. D is a distance to a point set, so
// |D(m) − D(m')| ≤ |m − m'|: the last computed D, or the one at the middle of the cell's
// super-cell (kSuperCells cells a side, computed once when first needed), moved here bounds
// it, and a cell far from every moved center is cold without a search of its own. Sets
// start (and reach) of the hot cells; returns how many vertices they hold.
int markHotCells(const ScanCells& cells, const MovedCenters& moved, ReachAt& reachAt,
                 ScanScratch& s) {
  const int n = cells.count();
  const int* dims = cells.dims;
  s.reach.resize(n);
  const int superDims[3] = {(dims[0] + kSuperCells - 1) / kSuperCells,
                            (dims[1] + kSuperCells - 1) / kSuperCells,
                            (dims[2] + kSuperCells - 1) / kSuperCells};
  s.superReach.assign(static_cast<size_t>(superDims[0]) * superDims[1] * superDims[2], -1.0f);
  Eigen::Vector3f lastMid = Eigen::Vector3f::Zero();
  float lastD = std::numeric_limits<float>::infinity();
  s.start.assign(n + 1, -1);
  int hotVertices = 0;
  for (int z = 0; z < dims[2]; ++z)
    for (int y = 0; y < dims[1]; ++y)
      for (int x = 0; x < dims[0]; ++x) {
        const int k = cells.at(x, y, z);
        if (s.count[k] == 0) continue;
        const Eigen::Vector3f mid = 0.5f * (s.lo[k] + s.hi[k]);
        const float twoH = (s.hi[k] - s.lo[k]).norm();
        // Cold when the nearest moved center is farther than D + 2h, D by any upper bound.
        auto cold = [&](float away, float d) { return away > (d + twoH) * kReachMargin; };
        const float low = moved.boxDistance(mid);
        const float chained = lastD + (mid - lastMid).norm();
        if (cold(low, chained)) continue;
        const int sx = x / kSuperCells, sy = y / kSuperCells, sz = z / kSuperCells;
        const Eigen::Vector3f superMid =
            cells.origin + cells.edge * (kSuperCells * Eigen::Vector3f(static_cast<float>(sx),
                                                                       static_cast<float>(sy),
                                                                       static_cast<float>(sz)) +
                                         Eigen::Vector3f::Constant(0.5f * kSuperCells));
        float& atSuper = s.superReach[sx + superDims[0] * (sy + superDims[1] * sz)];
        if (atSuper < 0) atSuper = reachAt(superMid);
        const float bound = std::min(chained, atSuper + (mid - superMid).norm());
        if (cold(low, bound)) continue;
        const float g = moved.nearestDistance(mid);
        if (cold(g, bound)) continue;
        lastMid = mid;
        lastD = reachAt(mid);
        s.reach[k] = lastD;
        if (cold(g, lastD)) continue;
        s.start[k] = hotVertices;
        hotVertices += s.count[k];
      }
  return hotVertices;
}

// Pass 2: the hot cells' vertices, grouped by cell.
void gatherHotVertices(int hotVertices, ScanScratch& s) {
  s.gathered.resize(hotVertices);
  s.fill.assign(s.start.begin(), s.start.end());
  const int nv = static_cast<int>(s.cellOf.size());
  for (int v = 0; v < nv; ++v)
    if (const int32_t at = s.fill[s.cellOf[v]]; at >= 0) {
      s.gathered[at] = v;
      ++s.fill[s.cellOf[v]];
    }
}

// Binds each hot cell's vertices in tiles and visits those bound to a moved center.
void bindHotCells(const Points& frame, const VertexBinder& binder, std::span<const char> moved,
                  const MovedCenters& movedCenters, const FrameBinding::TouchedVisitor& visit,
                  ScanScratch& s) {
  std::array<int32_t, TileNearest::kMaxK> entryCenters;
  std::array<float, TileNearest::kMaxK> entryWeights;
  const int n = static_cast<int>(s.count.size());
  for (int k = 0; k < n; ++k) {
    if (s.start[k] < 0) continue;
    const std::span<const int32_t> vertices(s.gathered.data() + s.start[k],
                                            static_cast<size_t>(s.count[k]));
    nearestInTiles(
        frame, vertices, s.lo[k], s.hi[k], moved, [](int32_t) { return false; },
        [&](int32_t i, const int32_t* nearest, const float* distances, int found) {
          const int c =
              binder.weigh(nearest, distances, found, entryCenters.data(), entryWeights.data());
          for (int j = 0; j < c; ++j)
            if (moved[entryCenters[j]]) {
              visit(vertices[i], std::span(entryCenters.data(), static_cast<size_t>(c)),
                    std::span(entryWeights.data(), static_cast<size_t>(c)));
              break;
            }
        },
        // A tile is out of reach by the cell's bound, moved to the tile's own middle.
        [&, cellMid = Eigen::Vector3f(0.5f * (s.lo[k] + s.hi[k])), d = s.reach[k]](
            const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
          const Eigen::Vector3f mid = 0.5f * (lo + hi);
          const float reach = (d + (mid - cellMid).norm() + (hi - lo).norm()) * kReachMargin;
          return !movedCenters.mayBeWithin(mid, reach);
        },
        [&](TileNearest& tile, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
          tile.prepare(binder.grid(), lo, hi, binder.wanted());
        },
        // Whole cells are tiles: candidates gathered once per cell cost less than the
        // tighter lists of octants save (measured: −10 % commit time at 100k vertices).
        std::numeric_limits<size_t>::max(), s.tiles);
  }
}

}  // namespace

void scanTouched(const Points& vertices, const Points& centers, const VertexBinder& binder,
                 std::span<const char> moved, std::span<const int32_t> movedCenters,
                 const FrameBinding::TouchedVisitor& visit) {
  const ScanCells cells(centers, binder.grid().cellSize(), static_cast<int>(vertices.rows()));
  ScanScratch scratch;
  countIntoCells(vertices, cells, scratch);
  const MovedCenters near(centers, movedCenters);
  ReachAt reachAt(binder);
  const int hot = markHotCells(cells, near, reachAt, scratch);
  if (hot == 0) return;
  gatherHotVertices(hot, scratch);
  bindHotCells(vertices, binder, moved, near, visit, scratch);
}

}  // namespace tvm
