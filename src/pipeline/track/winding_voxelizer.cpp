#include "pipeline/track/winding_voxelizer.h"

#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include "pipeline/track/boundary_cap.h"
#include "pipeline/track/fast_winding_number.h"

namespace tvm {
namespace {

constexpr int kBlock = 8;  // voxels per side of the blocks decided at once

struct Hit {
  uint32_t column;
  float z;
  int8_t delta;  // change of ν above the hit: +1 entering (normal down), −1 leaving
  bool operator<(const Hit& o) const { return column != o.column ? column < o.column : z < o.z; }
};

// Edge function of p against the edge u → v, evaluated in one canonical order of the two
// end points so the two triangles sharing an edge get bit-identical values (with opposite
// signs), and a column through the edge is counted for exactly one of them.
double edgeFunction(const Eigen::Vector2d& u, const Eigen::Vector2d& v, const Eigen::Vector2d& p) {
  const bool forward = u.x() < v.x() || (u.x() == v.x() && u.y() < v.y());
  const Eigen::Vector2d& a = forward ? u : v;
  const Eigen::Vector2d& b = forward ? v : u;
  const double e = (b.x() - a.x()) * (p.y() - a.y()) - (b.y() - a.y()) * (p.x() - a.x());
  return forward ? e : -e;
}

// Top-left rule for a counter-clockwise triangle: a column exactly on an edge belongs to the
// triangle for which the edge runs downwards (or leftwards when horizontal); the neighbour
// across it runs the other way.
bool ownsEdge(const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
  return v.y() < u.y() || (v.y() == u.y() && v.x() < u.x());
}

void addTriangleHits(const Eigen::Vector3d (&p)[3], const GridSpec& spec, std::vector<Hit>& hits) {
  const int nx = spec.dims.x(), ny = spec.dims.y();
  const double a = spec.voxelSize;
  Eigen::Vector2d q[3] = {p[0].head<2>(), p[1].head<2>(), p[2].head<2>()};
  double z[3] = {p[0].z(), p[1].z(), p[2].z()};
  const double area2 = edgeFunction(q[0], q[1], q[2]);
  if (area2 == 0.0) return;  // seen edge-on from the columns
  // Normal pointing up (area2 > 0): the column leaves the volume here going up.
  const int8_t delta = area2 > 0 ? -1 : 1;
  if (area2 < 0) std::swap(q[1], q[2]), std::swap(z[1], z[2]);
  const double area = std::abs(area2);
  const double xmin = std::min({q[0].x(), q[1].x(), q[2].x()});
  const double xmax = std::max({q[0].x(), q[1].x(), q[2].x()});
  const double ymin = std::min({q[0].y(), q[1].y(), q[2].y()});
  const double ymax = std::max({q[0].y(), q[1].y(), q[2].y()});
  const int i0 = std::max(0, static_cast<int>(std::ceil((xmin - spec.origin.x()) / a - 0.5)));
  const int i1 = std::min(nx - 1, static_cast<int>(std::floor((xmax - spec.origin.x()) / a - 0.5)));
  const int j0 = std::max(0, static_cast<int>(std::ceil((ymin - spec.origin.y()) / a - 0.5)));
  const int j1 = std::min(ny - 1, static_cast<int>(std::floor((ymax - spec.origin.y()) / a - 0.5)));
  const bool owns[3] = {ownsEdge(q[1], q[2]), ownsEdge(q[2], q[0]), ownsEdge(q[0], q[1])};
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const Eigen::Vector2d c(spec.origin.x() + (i + 0.5) * a, spec.origin.y() + (j + 0.5) * a);
      // e[k]: the edge opposite corner k, so e[k] / area is corner k's barycentric weight.
      const double e[3] = {edgeFunction(q[1], q[2], c), edgeFunction(q[2], q[0], c),
                           edgeFunction(q[0], q[1], c)};
      bool inside = true;
      for (int k = 0; k < 3 && inside; ++k)
        inside = e[k] > 0 || (e[k] == 0 && owns[k]);
      if (!inside) continue;
      const double zHit = (e[0] * z[0] + e[1] * z[1] + e[2] * z[2]) / area;
      hits.push_back({static_cast<uint32_t>(i + nx * j), static_cast<float>(zHit), delta});
    }
}

// Every column's crossings by the closed mesh (the mesh and its cap), sorted along z: those
// of column c are hits[start[c] .. start[c + 1]).
struct ColumnCrossings {
  std::vector<Hit> hits;
  std::vector<uint32_t> start;
};

ColumnCrossings crossColumns(const Mesh& mesh, const Mesh& cap, const GridSpec& spec) {
  ColumnCrossings crossings;
  std::vector<Hit>& hits = crossings.hits;
  for (const Mesh* part : {&mesh, &cap})
    for (Eigen::Index t = 0; t < part->triangles.rows(); ++t) {
      Eigen::Vector3d p[3];
      for (int c = 0; c < 3; ++c)
        p[c] = part->vertices.row(part->triangles(t, c)).cast<double>().transpose();
      addTriangleHits(p, spec, hits);
    }
  tbb::parallel_sort(hits.begin(), hits.end());
  std::vector<uint32_t>& start = crossings.start;
  start.assign(static_cast<size_t>(spec.dims.x()) * spec.dims.y() + 1, 0);
  for (const Hit& h : hits)
    ++start[h.column + 1];
  for (size_t c = 1; c < start.size(); ++c)
    start[c] += start[c - 1];
  return crossings;
}

// One kBlock × kBlock tile of columns, voxelized: the closed mesh's signed crossing count ν
// below every voxel centre, then inside where ν minus the cap's winding number exceeds ½ —
// decided a whole block at once where a bound of the cap's winding number over the block's
// ball settles every voxel of it, split into octants where it does not.
class WindingTile {
 public:
  WindingTile(const GridSpec& spec, const ColumnCrossings& crossings,
              const FastWindingNumber& capWinding)
      : spec_(spec),
        crossings_(crossings),
        capWinding_(capWinding),
        flags_(static_cast<size_t>(spec.dims.z())) {}

  // Voxelizes tile (tx, ty) into its columns of `columns`.
  void voxelize(int tx, int ty, std::vector<std::vector<ZRun>>& columns) {
    const int nx = spec_.dims.x(), ny = spec_.dims.y(), nz = spec_.dims.z();
    i0_ = tx * kBlock, j0_ = ty * kBlock;
    sx_ = std::min(kBlock, nx - i0_), sy_ = std::min(kBlock, ny - j0_);
    nu_.assign(static_cast<size_t>(kBlock) * kBlock * nz, 0);
    inside_.assign(nu_.size(), 0);
    countCrossings();
    for (int k0 = 0; k0 < nz; k0 += kBlock)
      decide(0, 0, k0, kBlock);
    for (int dj = 0; dj < sy_; ++dj)
      for (int di = 0; di < sx_; ++di) {
        for (int k = 0; k < nz; ++k)
          flags_[k] = inside_[at(di, dj, k)];
        columns[static_cast<size_t>(i0_ + di) + static_cast<size_t>(nx) * (j0_ + dj)] =
            runsFromFlags(flags_);
      }
  }
  int64_t evaluations() const { return evaluations_; }

 private:
  // Voxel (di, dj, k) of the tile: x fastest, then y, then z.
  static size_t at(int di, int dj, int k) {
    return static_cast<size_t>(di) + kBlock * (dj + static_cast<size_t>(kBlock) * k);
  }

  // ν of every voxel: the crossings below its centre, summed up its column.
  void countCrossings() {
    const int nx = spec_.dims.x(), nz = spec_.dims.z();
    const double a = spec_.voxelSize;
    const std::vector<Hit>& hits = crossings_.hits;
    for (int dj = 0; dj < sy_; ++dj)
      for (int di = 0; di < sx_; ++di) {
        const size_t c = static_cast<size_t>(i0_ + di) + static_cast<size_t>(nx) * (j0_ + dj);
        uint32_t h = crossings_.start[c];
        int count = 0;
        for (int k = 0; k < nz; ++k) {
          const double zc = spec_.origin.z() + (k + 0.5) * a;
          while (h < crossings_.start[c + 1] && hits[h].z < zc)
            count += hits[h++].delta;
          nu_[at(di, dj, k)] = static_cast<int16_t>(count);
        }
      }
  }

  // Decides the block of size s at (di0, dj0, k0) of the tile, splitting when needed.
  void decide(int di0, int dj0, int k0, int s) {
    const int ex = std::min(di0 + s, sx_), ey = std::min(dj0 + s, sy_),
              ez = std::min(k0 + s, spec_.dims.z());
    if (di0 >= ex || dj0 >= ey || k0 >= ez) return;
    if (capWinding_.empty()) {
      for (int k = k0; k < ez; ++k)
        for (int dj = dj0; dj < ey; ++dj)
          for (int di = di0; di < ex; ++di)
            inside_[at(di, dj, k)] = nu_[at(di, dj, k)] > 0;  // ν − 0 > ½
      return;
    }
    // Centre and reach of the block's voxel centres.
    const Eigen::Vector3d lo = spec_.voxelCenter(i0_ + di0, j0_ + dj0, k0);
    const Eigen::Vector3d hi = spec_.voxelCenter(i0_ + ex - 1, j0_ + ey - 1, ez - 1);
    const Eigen::Vector3d centre = (lo + hi) / 2;
    if (s == 1) {
      ++evaluations_;
      inside_[at(di0, dj0, k0)] = nu_[at(di0, dj0, k0)] - capWinding_(centre) > 0.5;
      return;
    }
    const auto estimate = capWinding_.overBall(centre, (hi - lo).norm() / 2);
    ++evaluations_;
    const double wLo = estimate.value - estimate.variation,
                 wHi = estimate.value + estimate.variation;
    bool decided = std::isfinite(estimate.variation);
    for (int k = k0; k < ez && decided; ++k)
      for (int dj = dj0; dj < ey && decided; ++dj)
        for (int di = di0; di < ex && decided; ++di) {
          const double threshold = nu_[at(di, dj, k)] - 0.5;  // inside when w_C < this
          decided = threshold > wHi || threshold < wLo;
        }
    if (decided) {
      for (int k = k0; k < ez; ++k)
        for (int dj = dj0; dj < ey; ++dj)
          for (int di = di0; di < ex; ++di)
            inside_[at(di, dj, k)] = nu_[at(di, dj, k)] - 0.5 > wHi;
      return;
    }
    const int half = s / 2;
    for (int oz : {0, half})
      for (int oy : {0, half})
        for (int ox : {0, half})
          decide(di0 + ox, dj0 + oy, k0 + oz, half);
  }

  const GridSpec& spec_;
  const ColumnCrossings& crossings_;
  const FastWindingNumber& capWinding_;
  int i0_ = 0, j0_ = 0, sx_ = 0, sy_ = 0;  // the tile's first column and its size
  std::vector<int16_t> nu_;                // ν per voxel of the tile
  std::vector<uint8_t> inside_;            // the result, same layout
  std::vector<uint8_t> flags_;             // one column of it
  int64_t evaluations_ = 0;                // of the cap's winding number
};

}  // namespace

VoxelGrid voxelizeByWindingNumber(const Mesh& mesh, const GridSpec& spec, double beta,
                                  WindingVoxelizerStats* stats) {
  const int nx = spec.dims.x(), ny = spec.dims.y();
  const Mesh cap = boundaryCap(mesh);
  const FastWindingNumber capWinding(cap, beta);
  const ColumnCrossings crossings = crossColumns(mesh, cap, spec);
  std::vector<std::vector<ZRun>> columns(static_cast<size_t>(nx) * ny);
  std::atomic<int64_t> evaluations{0};
  const int tilesX = (nx + kBlock - 1) / kBlock, tilesY = (ny + kBlock - 1) / kBlock;
  tbb::parallel_for(tbb::blocked_range2d<int>(0, tilesY, 0, tilesX), [&](const auto& range) {
    WindingTile tile(spec, crossings, capWinding);
    for (int ty = range.rows().begin(); ty < range.rows().end(); ++ty)
      for (int tx = range.cols().begin(); tx < range.cols().end(); ++tx)
        tile.voxelize(tx, ty, columns);
    evaluations += tile.evaluations();
  });
  if (stats) {
    stats->capTriangles = cap.triangles.rows();
    stats->capEvaluations = evaluations;
  }
  return VoxelGrid(spec, columns);
}

VoxelGrid voxelizeByWindingNumberPerVoxel(const Mesh& mesh, const GridSpec& spec, double beta) {
  const FastWindingNumber winding(mesh, beta);
  const int nx = spec.dims.x(), ny = spec.dims.y(), nz = spec.dims.z();
  std::vector<std::vector<ZRun>> columns(static_cast<size_t>(nx) * ny);
  tbb::parallel_for(size_t{0}, columns.size(), [&](size_t c) {
    const int i = static_cast<int>(c % nx), j = static_cast<int>(c / nx);
    std::vector<uint8_t> flags(static_cast<size_t>(nz));
    for (int k = 0; k < nz; ++k)
      flags[k] = winding(spec.voxelCenter(i, j, k)) > 0.5;
    columns[c] = runsFromFlags(flags);
  });
  return VoxelGrid(spec, columns);
}

}  // namespace tvm
