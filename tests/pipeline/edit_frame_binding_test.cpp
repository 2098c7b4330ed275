// The center grid against brute-force k-nearest (ties by index), and the block-wise frame
// binding against binding the whole frame at once: the same entries for every vertex, and
// the blocks near a set of centers hold every vertex bound to one of them.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "pipeline/edit/center_grid.h"
#include "pipeline/edit/frame_binding.h"
#include "pipeline/edit/frame_binding_internals.h"
#include "pipeline/edit/surface_binding.h"
#include "pipeline/edit/tile_nearest.h"

namespace tvm {
namespace {

// Points on a thin, bent shell (like a body's surface: most of the bounding box empty).
Points shell(int n, unsigned seed, float radius) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> g(0.0f, 1.0f);
  std::uniform_real_distribution<float> u(0.95f, 1.05f);
  Points p(n, 3);
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3f d(g(rng), g(rng), g(rng));
    d = radius * u(rng) * d.normalized();
    d.x() *= 3.0f;  // elongated
    p.row(i) = d.transpose();
  }
  return p;
}

TEST(EditCenterGrid, NearestMatchesBruteForceIncludingTies) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  Points centers = shell(900, 1, 0.8f);
  // Duplicates and a lattice: equal distances, which must be ordered by index.
  for (int i = 0; i < 50; ++i)
    centers.row(800 + i) = centers.row(i);
  for (int i = 0; i < 50; ++i)
    centers.row(850 + i) << static_cast<float>(i % 5) * 0.25f,
        static_cast<float>(i / 5 % 5) * 0.25f, static_cast<float>(i / 25) * 0.25f;
  const CenterGrid grid(centers);
  for (int q = 0; q < 600; ++q) {
    // Queries inside, on and far outside the points' box.
    Eigen::Vector3f p(u(rng), u(rng), u(rng));
    p *= q % 3 == 0 ? 4.0f : 1.2f;
    if (q % 7 == 0) p = centers.row(q).transpose();
    if (q % 11 == 0) p << 0.125f, 0.25f, 0.0f;  // equidistant from lattice points
    const int k = 1 + q % 20;
    std::vector<std::pair<float, int32_t>> expected;
    for (int c = 0; c < centers.rows(); ++c) {
      const float dx = p.x() - centers(c, 0), dy = p.y() - centers(c, 1),
                  dz = p.z() - centers(c, 2);
      expected.push_back({dx * dx + dy * dy + dz * dz, c});
    }
    std::sort(expected.begin(), expected.end());
    std::vector<int32_t> ids(k);
    std::vector<float> d2(k);
    ASSERT_EQ(grid.nearest(p.data(), k, ids.data(), d2.data()), k);
    for (int i = 0; i < k; ++i) {
      ASSERT_EQ(ids[i], expected[i].second) << "query " << q << " rank " << i;
      ASSERT_EQ(d2[i], expected[i].first);
    }
  }
  // More than there are: all of them.
  std::vector<int32_t> ids(1000);
  std::vector<float> d2(1000);
  EXPECT_EQ(grid.nearest(centers.row(0).data(), 1000, ids.data(), d2.data()), 900);
}

// Brute-force k nearest of p by (squared distance, index), distances computed as the grid does.
std::vector<std::pair<float, int32_t>> bruteNearest(const Points& centers, const float* p) {
  std::vector<std::pair<float, int32_t>> all;
  for (int c = 0; c < centers.rows(); ++c) {
    const float dx = p[0] - centers(c, 0), dy = p[1] - centers(c, 1), dz = p[2] - centers(c, 2);
    all.push_back({dx * dx + dy * dy + dz * dz, c});
  }
  std::sort(all.begin(), all.end());
  return all;
}

TEST(EditTileNearest, MatchesBruteForceInsideAndOutsideItsBoxIncludingTies) {
  Points centers = shell(700, 8, 0.8f);
  // Duplicates and a lattice, so equal distances must be ordered by index.
  for (int i = 0; i < 40; ++i)
    centers.row(600 + i) = centers.row(i);
  for (int i = 0; i < 60; ++i)
    centers.row(640 + i) << static_cast<float>(i % 4) * 0.125f,
        static_cast<float>(i / 4 % 5) * 0.125f, static_cast<float>(i / 20) * 0.125f;
  const CenterGrid grid(centers);
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  TileNearest tile;
  int outside = 0;
  for (int t = 0; t < 120; ++t) {
    // Tiles of different sizes on, inside and beside the shell, and around the lattice.
    Eigen::Vector3f lo(2.4f * u(rng) - 1.2f, 1.8f * u(rng) - 0.9f, 1.8f * u(rng) - 0.9f);
    if (t % 5 == 0) lo << 0.0f, 0.0f, 0.0f;
    const Eigen::Vector3f hi = lo + Eigen::Vector3f::Constant(0.02f + 0.4f * u(rng));
    const int k = 1 + t % 17;
    tile.prepare(grid, lo, hi, k);
    EXPECT_LE(tile.candidateCount(), static_cast<int>(centers.rows()));
    for (int q = 0; q < 30; ++q) {
      Eigen::Vector3f p = lo + (hi - lo).cwiseProduct(Eigen::Vector3f(u(rng), u(rng), u(rng)));
      if (q == 0) p = lo;  // corners and lattice points: exact ties
      if (q == 1) p = hi;
      if (q == 2 && t % 5 == 0) p << 0.0625f, 0.125f, 0.0f;
      if (q == 3) p = hi + Eigen::Vector3f::Constant(0.3f), ++outside;  // outside: still exact
      const auto expected = bruteNearest(centers, p.data());
      std::vector<int32_t> ids(k);
      std::vector<float> d2(k);
      ASSERT_EQ(tile.nearest(p.data(), ids.data(), d2.data()), k);
      for (int i = 0; i < k; ++i) {
        ASSERT_EQ(ids[i], expected[i].second) << "tile " << t << " query " << q << " rank " << i;
        ASSERT_EQ(d2[i], expected[i].first);
      }
    }
  }
  EXPECT_GT(outside, 0);
  // More wanted than there are centers: all of them.
  const Points few = centers.topRows(5);
  const CenterGrid small(few);
  tile.prepare(small, few.colwise().minCoeff().transpose(), few.colwise().maxCoeff().transpose(),
               9);
  std::vector<int32_t> ids(9);
  std::vector<float> d2(9);
  EXPECT_EQ(tile.nearest(few.row(2).data(), ids.data(), d2.data()), 5);
}

// Published k = 8 and automatic k, each with published and softmin weights.
std::vector<BindingSettings> everyBinding() {
  std::vector<BindingSettings> all;
  for (int neighbors : {8, 0})
    for (BindingWeights weights : {BindingWeights::LinearDistance, BindingWeights::Softmin}) {
      BindingSettings s;
      s.neighbors = neighbors;
      s.weights = weights;
      all.push_back(s);
    }
  return all;
}

TEST(EditFrameBinding, BlocksGiveTheWholeFrameBindingAndFindEveryBoundVertex) {
  const Points centers = shell(400, 5, 0.7f);
  const Points vertices = shell(6000, 6, 0.8f);
  for (const BindingSettings& s : everyBinding()) {
    const SurfaceBinding whole = bindSurface(vertices, centers, s);
    const FrameBinding binding(vertices, centers, s);
    const FrameBindingInternals blocks(binding);
    ASSERT_GT(blocks.blockCount(), 10);
    // A few scattered centers, then a cluster: the blocks near them, bound, must hold
    // every vertex the whole binding ties to one of them, with the same entries.
    std::vector<int32_t> cluster;
    for (int c = 0; c < centers.rows(); ++c)
      if ((centers.row(c) - centers.row(10)).norm() < 0.4f) cluster.push_back(c);
    ASSERT_GT(cluster.size(), 5u);
    for (const std::vector<int32_t>& moved : {std::vector<int32_t>{7}, cluster}) {
      const std::vector<int32_t> near = blocks.blocksNear(moved);
      EXPECT_LT(static_cast<int>(near.size()), blocks.blockCount());
      blocks.bind(near);
      std::vector<char> found(vertices.rows(), 0);
      for (int32_t b : near) {
        const auto vs = blocks.blockVertices(b);
        for (size_t i = 0; i < vs.size(); ++i) {
          found[vs[i]] = 1;
          const auto c = blocks.centersOf(b, static_cast<int>(i));
          const auto w = blocks.weightsOf(b, static_cast<int>(i));
          ASSERT_TRUE(std::equal(c.begin(), c.end(), whole.centersOf(vs[i]).begin(),
                                 whole.centersOf(vs[i]).end()));
          ASSERT_TRUE(std::equal(w.begin(), w.end(), whole.weightsOf(vs[i]).begin(),
                                 whole.weightsOf(vs[i]).end()));
        }
      }
      for (int32_t c : moved)
        for (int32_t v : whole.verticesOf(c))
          ASSERT_TRUE(found[v]) << "vertex " << v << " bound to " << c << " not in a near block";
    }
    EXPECT_FALSE(binding.fullyBound());
    const FrameBinding laidOut(vertices, centers, s);
    // Lays it out, binds nothing.
    ASSERT_EQ(FrameBindingInternals(laidOut).blockCount(), blocks.blockCount());
    const size_t layoutBytes = laidOut.memoryBytes();
    binding.bindAll();
    EXPECT_TRUE(binding.fullyBound());
    EXPECT_EQ(blocks.boundBlockCount(), blocks.blockCount());
    for (int v = 0; v < vertices.rows(); ++v) {
      const auto c = binding.centersOf(v);
      ASSERT_TRUE(
          std::equal(c.begin(), c.end(), whole.centersOf(v).begin(), whole.centersOf(v).end()));
    }
    // Entries are stored as they are (a center and a weight each, where the vertex keeps
    // them), not in slots for the most a vertex could have: automatic k gives ~4 of up to
    // 32, so slots would take several times this.
    const size_t entryBytes = 8 * whole.centers.size();
    const size_t perVertex = 1 + sizeof(void*);
    EXPECT_LE(binding.memoryBytes(), layoutBytes + entryBytes + perVertex * vertices.rows())
        << "neighbours " << s.neighbors;
  }
}

// Per vertex: whether the whole binding ties it to a center flagged in `moved`.
std::vector<char> boundToMoved(const SurfaceBinding& whole, const std::vector<char>& moved) {
  std::vector<char> bound(whole.vertexCount(), 0);
  for (int v = 0; v < whole.vertexCount(); ++v)
    for (int32_t c : whole.centersOf(v))
      bound[v] = bound[v] || moved[c];
  return bound;
}

// Whether entries (centers, weights) are the whole binding's for vertex v, bit for bit.
bool sameEntries(const SurfaceBinding& whole, int v, std::span<const int32_t> c,
                 std::span<const float> w) {
  return std::equal(c.begin(), c.end(), whole.centersOf(v).begin(), whole.centersOf(v).end()) &&
         std::equal(w.begin(), w.end(), whole.weightsOf(v).begin(), whole.weightsOf(v).end());
}

TEST(EditFrameBinding, TouchedVerticesAreExactlyThoseBoundToAMovedCenter) {
  // Many vertices per center (as at 100k vertices × 1000 centers), so blocks split into tiles
  // and most vertices of a reached block are proven unaffected by the distance bound.
  const Points centers = shell(300, 11, 0.7f);
  const Points vertices = shell(30000, 12, 0.8f);
  for (const BindingSettings& s : everyBinding()) {
    const SurfaceBinding whole = bindSurface(vertices, centers, s);
    const FrameBinding binding(vertices, centers, s);
    const FrameBindingInternals blocks(binding);
    std::mt19937 rng(13);
    for (int round = 0; round < 3; ++round) {
      // A cluster of moved centers and a few scattered ones.
      std::vector<char> moved(centers.rows(), 0);
      const int seed = static_cast<int>(rng() % centers.rows());
      std::vector<int32_t> list;
      for (int c = 0; c < centers.rows(); ++c)
        if ((centers.row(c) - centers.row(seed)).norm() < 0.3f || rng() % 97 == 0) {
          moved[c] = 1;
          list.push_back(c);
        }
      std::vector<char> got(vertices.rows(), 0);
      for (int32_t b : blocks.blocksNear(list)) {
        std::vector<int32_t> touched;
        blocks.touchedVertices(b, moved, touched);
        for (int32_t i : touched) {
          const int32_t v = blocks.blockVertices(b)[i];
          ASSERT_FALSE(got[v]) << "listed twice";
          got[v] = 1;
          ASSERT_TRUE(sameEntries(whole, v, blocks.centersOf(b, i), blocks.weightsOf(b, i)));
        }
      }
      ASSERT_EQ(got, boundToMoved(whole, moved)) << "round " << round;
    }
    // Vertices proven unaffected were left unbound; binding everything now still gives
    // the whole binding.
    EXPECT_FALSE(binding.fullyBound());
    binding.bindAll();
    for (int v = 0; v < vertices.rows(); ++v) {
      const auto c = binding.centersOf(v);
      ASSERT_TRUE(
          std::equal(c.begin(), c.end(), whole.centersOf(v).begin(), whole.centersOf(v).end()));
    }
  }
}

TEST(EditFrameBinding, ScanWithoutLayoutVisitsExactlyTheVerticesBoundToAMovedCenter) {
  // A frame nothing was laid out for is scanned: the same vertices and entries as the whole
  // binding, each once, and nothing kept. Vertices beyond the centers' box (the shell is
  // wider, a few far out) fall into border cells and must not be missed.
  const Points centers = shell(300, 21, 0.7f);
  Points vertices = shell(30000, 22, 0.8f);
  for (int v = 0; v < 40; ++v)
    vertices.row(v) *= 3.0f;
  for (const BindingSettings& s : everyBinding()) {
    const SurfaceBinding whole = bindSurface(vertices, centers, s);
    const FrameBinding cold(vertices, centers, s);
    const size_t coldBytes = cold.memoryBytes();
    std::mt19937 rng(23);
    // One center, a cluster with a few scattered ones, and most of them (more than a
    // short list, so cells look their moved centers up in the grid).
    for (int round = 0; round < 4; ++round) {
      std::vector<char> moved(centers.rows(), 0);
      std::vector<int32_t> list;
      const int seed = static_cast<int>(rng() % centers.rows());
      for (int c = 0; c < centers.rows(); ++c) {
        const float d = (centers.row(c) - centers.row(seed)).norm();
        const bool in = round == 0   ? c == seed
                        : round == 3 ? rng() % 4 != 0
                                     : d < 0.3f || rng() % 97 == 0;
        if (in) {
          moved[c] = 1;
          list.push_back(c);
        }
      }
      std::vector<char> got(vertices.rows(), 0);
      cold.forEachTouched(moved, list,
                          [&](int32_t v, std::span<const int32_t> c, std::span<const float> w) {
                            ASSERT_FALSE(got[v]) << "visited twice";
                            got[v] = 1;
                            ASSERT_TRUE(sameEntries(whole, v, c, w));
                          });
      ASSERT_EQ(got, boundToMoved(whole, moved))
          << "round " << round << ", " << list.size() << " moved";
      EXPECT_FALSE(cold.laidOut());
      EXPECT_EQ(cold.memoryBytes(), coldBytes);
    }
  }
}

}  // namespace
}  // namespace tvm
