#include "pipeline/track/parity_voxelizer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

// Every expression below is evaluated as written, each operation rounded to its type: the
// reference's results depend on it. CMake builds this file with -ffp-contract=off so that a
// target with FMA does not fuse a product into a sum.

namespace tvm {

namespace {

// The reference's ray positions along x or y: origin + ((i · a) + a / 2), each step in float32.
std::vector<float> rayCoordinates(float origin, float a, int n) {
  std::vector<float> c(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i)
    c[i] = origin + (static_cast<float>(i) * a + a / 2);
  return c;
}

// The reference's samples along a column: accumulated in float32.
std::vector<float> columnSamples(float origin, float a, int n) {
  std::vector<float> z(static_cast<size_t>(n));
  float zf = origin + a / 2;
  for (int k = 0; k < n; ++k) {
    z[k] = zf;
    zf += a;
  }
  return z;
}

// One triangle, with what the reference computes from it alone.
struct RayTriangle {
  float x0, y0;
  double e1x, e1y, e2x, e2y, area;  // float32 edges from vertex 0, widened; xy cross product
  float nx, ny, nz, offset;         // float32 plane normal and n · p0

  RayTriangle(const Eigen::Vector3f& p0, const Eigen::Vector3f& p1, const Eigen::Vector3f& p2)
      : x0(p0.x()), y0(p0.y()) {
    const float v1x = p1.x() - p0.x(), v1y = p1.y() - p0.y(), v1z = p1.z() - p0.z();
    const float v2x = p2.x() - p0.x(), v2y = p2.y() - p0.y(), v2z = p2.z() - p0.z();
    e1x = v1x, e1y = v1y, e2x = v2x, e2y = v2y;
    area = e1x * e2y - e1y * e2x;
    nx = v1y * v2z - v1z * v2y;
    ny = v1z * v2x - v1x * v2z;
    nz = v1x * v2y - v1y * v2x;
    // (x + y) + z, the order SSE4.1's dpps sums in (the reference's Vector3.Dot on x64).
    offset = p0.x() * nx + p0.y() * ny + p0.z() * nz;
  }

  // Inclusive: on an edge or a vertex counts. Written as the reference's comparisons, so a
  // NaN would pass them the same way.
  bool meets(float qx, float qy) const {
    const float dx = qx - x0, dy = qy - y0;
    const double rx = dx, ry = dy;
    if (area == 0.0) return false;
    const double alpha = (e1x * ry - e1y * rx) / area;
    if (alpha < 0) return false;
    const double beta = (rx * e2y - ry * e2x) / area;
    if (beta < 0) return false;
    return !((1 - alpha - beta) < 0);
  }

  float depth(float qx, float qy) const { return (offset - nx * qx - ny * qy) / nz; }
};

struct Hit {
  uint32_t column;
  float z;
  bool operator<(const Hit& o) const { return column != o.column ? column < o.column : z < o.z; }
};

// First index whose coordinate is >= v (lower) or > v (upper) in a nondecreasing list.
int lowerIndex(const std::vector<float>& c, double v) {
  return static_cast<int>(std::lower_bound(c.begin(), c.end(), v) - c.begin());
}
int upperIndex(const std::vector<float>& c, double v) {
  return static_cast<int>(std::upper_bound(c.begin(), c.end(), v) - c.begin());
}

// Every (column, z) where a ray meets a triangle, sorted. A triangle is tried only on the
// columns within its xy box widened by a margin far above float32 rounding, which is all
// the inclusive test can accept; the test itself decides.
std::vector<Hit> rayHits(const Mesh& mesh, const std::vector<float>& xs,
                         const std::vector<float>& ys, float a) {
  std::vector<Hit> hits;
  const uint32_t nx = static_cast<uint32_t>(xs.size());
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    Eigen::Vector3f p[3];
    for (int c = 0; c < 3; ++c)
      p[c] = mesh.vertices.row(mesh.triangles(t, c)).transpose();
    const RayTriangle triangle(p[0], p[1], p[2]);
    if (triangle.area == 0.0) continue;  // edge-on to the rays
    const Eigen::Vector3f lo = p[0].cwiseMin(p[1]).cwiseMin(p[2]);
    const Eigen::Vector3f hi = p[0].cwiseMax(p[1]).cwiseMax(p[2]);
    const double margin = 0x1p-16 * (double(hi.x() - lo.x()) + double(hi.y() - lo.y()) + a);
    const int i0 = lowerIndex(xs, lo.x() - margin), i1 = upperIndex(xs, hi.x() + margin);
    const int j0 = lowerIndex(ys, lo.y() - margin), j1 = upperIndex(ys, hi.y() + margin);
    for (int j = j0; j < j1; ++j)
      for (int i = i0; i < i1; ++i) {
        if (!triangle.meets(xs[i], ys[j])) continue;
        const float z = triangle.depth(xs[i], ys[j]);
        if (std::isnan(z)) continue;  // below no sample
        hits.push_back({static_cast<uint32_t>(i) + nx * static_cast<uint32_t>(j), z});
      }
  }
  std::sort(hits.begin(), hits.end());
  return hits;
}

// Runs of one column from its sorted hits: sample k is inside when an odd number of hits lie
// strictly below it, i.e. between hit 2m and hit 2m+1 (after the last one of an odd count).
std::vector<ZRun> columnRuns(const Hit* begin, const Hit* end, const std::vector<float>& zs) {
  const auto firstAbove = [&](float z) {  // first sample with the hit strictly below it
    return static_cast<int32_t>(std::upper_bound(zs.begin(), zs.end(), z) - zs.begin());
  };
  std::vector<ZRun> runs;
  for (const Hit* h = begin; h < end; h += 2) {
    const int32_t from = firstAbove(h->z);
    const int32_t to = h + 1 < end ? firstAbove((h + 1)->z) : static_cast<int32_t>(zs.size());
    if (to <= from) continue;
    if (!runs.empty() && runs.back().end >= from)
      runs.back().end = std::max(runs.back().end, to);
    else
      runs.push_back({from, to});
  }
  return runs;
}

}  // namespace

VoxelGrid voxelizeByParity(const Mesh& mesh, const GridSpec& spec) {
  const float a = static_cast<float>(spec.voxelSize);
  const std::vector<float> xs =
      rayCoordinates(static_cast<float>(spec.origin.x()), a, spec.dims.x());
  const std::vector<float> ys =
      rayCoordinates(static_cast<float>(spec.origin.y()), a, spec.dims.y());
  const std::vector<float> zs =
      columnSamples(static_cast<float>(spec.origin.z()), a, spec.dims.z());
  const std::vector<Hit> hits = rayHits(mesh, xs, ys, a);
  std::vector<std::vector<ZRun>> columns(xs.size() * ys.size());
  for (size_t h = 0; h < hits.size();) {
    size_t end = h;
    while (end < hits.size() && hits[end].column == hits[h].column)
      ++end;
    columns[hits[h].column] = columnRuns(hits.data() + h, hits.data() + end, zs);
    h = end;
  }
  return VoxelGrid(spec, columns);
}

}  // namespace tvm
