#include "pipeline/edit/frame_binding.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <cmath>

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
  std::once_flag once;
  std::vector<int32_t> offsets;  // per block vertex, + 1
  std::vector<int32_t> centers;
  std::vector<float> weights;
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
  while (static_cast<double>(l.dims[0]) * l.dims[1] * l.dims[2] > nv / 2.0 + 64) {
    l.edge *= 1.25f;
    setDims();
  }
  const int cells = l.dims[0] * l.dims[1] * l.dims[2];

  // Counting sort of the vertices by cell; the occupied cells become the blocks, in order.
  std::vector<int32_t> key(nv);
  std::vector<int32_t> count(cells, 0);
  for (int v = 0; v < nv; ++v) {
    int c[3];
    for (int a = 0; a < 3; ++a)
      c[a] =
          std::clamp(static_cast<int>((vertices(v, a) - l.origin[a]) / l.edge), 0, l.dims[a] - 1);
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
  std::vector<int32_t> fill(blockStart_.begin(), blockStart_.end() - 1);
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
      std::vector<int32_t> ids(slots);
      std::vector<float> d2(slots);
      for (int b = r.begin(); b < r.end(); ++b) {
        Eigen::Vector3f blo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
        Eigen::Vector3f bhi = -blo;
        for (int32_t v : blockVertices(b)) {
          blo = blo.cwiseMin(vertices.row(v).transpose());
          bhi = bhi.cwiseMax(vertices.row(v).transpose());
        }
        const Eigen::Vector3f mid = 0.5f * (blo + bhi);
        const int n = binder_.grid().nearest(mid.data(), slots, ids.data(), d2.data());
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

void FrameBinding::bindBlock(int block) const {
  Block& b = blocks_[block];
  std::call_once(b.once, [&] {
    const auto vertices = blockVertices(block);
    const int slots = binder_.slots();
    const int want = binder_.wanted();
    // One candidate list for the whole block (its vertices are near each other); reused
    // buffers per thread.
    thread_local TileNearest tile;
    tile.prepare(binder_.grid(), layout_->lo[block], layout_->hi[block], want);
    std::array<int32_t, 65> ids;
    std::array<float, 65> d2;
    const size_t n = vertices.size();
    b.offsets.resize(n + 1);
    b.centers.resize(n * slots);
    b.weights.resize(n * slots);
    int32_t at = 0;
    b.offsets[0] = 0;
    for (size_t i = 0; i < n; ++i) {
      const int found = tile.nearest(vertices_->row(vertices[i]).data(), ids.data(), d2.data());
      at +=
          binder_.weigh(ids.data(), d2.data(), found, b.centers.data() + at, b.weights.data() + at);
      b.offsets[i + 1] = at;
    }
    b.centers.resize(at);
    b.weights.resize(at);
    b.centers.shrink_to_fit();
    b.weights.shrink_to_fit();
    layout_->boundBytes += 4 * (b.offsets.capacity() + b.centers.capacity() + b.weights.capacity());
    ++bound_;
  });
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
  const Block& b = blocks_[block];
  return {b.centers.data() + b.offsets[i], static_cast<size_t>(b.offsets[i + 1] - b.offsets[i])};
}

std::span<const float> FrameBinding::weightsOf(int block, int i) const {
  const Block& b = blocks_[block];
  return {b.weights.data() + b.offsets[i], static_cast<size_t>(b.offsets[i + 1] - b.offsets[i])};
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
