#pragma once
// Binding work over a group of nearby vertices — a block of a laid-out frame
// (frame_binding.cpp) or a cell of a scan (frame_scan.cpp) — in tiles with one candidate list
// each (tile_nearest.h). Internal to the frame binding.
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <span>
#include <vector>

#include "pipeline/edit/tile_nearest.h"
#include "pipeline/model/geometry.h"

namespace tvm {

// Reaches (distance bounds) are trusted with this relative margin, so rounding never drops a
// vertex or a block.
inline constexpr float kReachMargin = 1.0f + 1e-4f;

// What nearestInTiles works in, kept by its caller across calls so that a pass over many
// groups costs no fresh memory per group.
struct TileScratch {
  std::array<std::vector<int32_t>, 8> tiles;  // the group's vertices, by octant
  TileNearest nearest;
  std::vector<int32_t> movedSlots;  // the tile's candidates flagged as moved
};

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
                    Prepare&& prepare, size_t tileVertices, TileScratch& scratch) {
  const size_t n = vertices.size();
  // The vertices in tiles: all of them, or by octant of the box.
  std::array<std::vector<int32_t>, 8>& tiles = scratch.tiles;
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
  TileNearest& tile = scratch.nearest;
  std::vector<int32_t>& movedSlots = scratch.movedSlots;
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

}  // namespace tvm
