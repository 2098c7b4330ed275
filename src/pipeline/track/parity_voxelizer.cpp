#include "pipeline/track/parity_voxelizer.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace tvm {

VoxelGrid voxelizeByParity(const Mesh& mesh, const GridSpec& spec) {
  const int nx = spec.dims.x(), ny = spec.dims.y(), nz = spec.dims.z();
  const double a = spec.voxelSize;
  // (column, z) of every ray-triangle hit; sorted afterwards so the result does not depend on
  // triangle order.
  std::vector<std::pair<uint32_t, double>> hits;
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    Eigen::Vector3d p[3];
    for (int c = 0; c < 3; ++c)
      p[c] = mesh.vertices.row(mesh.triangles(t, c)).cast<double>().transpose();
    const double area2 = (p[1].x() - p[0].x()) * (p[2].y() - p[0].y()) -
                         (p[2].x() - p[0].x()) * (p[1].y() - p[0].y());
    if (area2 == 0.0) continue;  // seen edge-on from the ray: no proper hit
    const double xmin = std::min({p[0].x(), p[1].x(), p[2].x()});
    const double xmax = std::max({p[0].x(), p[1].x(), p[2].x()});
    const double ymin = std::min({p[0].y(), p[1].y(), p[2].y()});
    const double ymax = std::max({p[0].y(), p[1].y(), p[2].y()});
    // Columns whose centre x = ox + (i + ½) a lies in [xmin, xmax].
    const int i0 = std::max(0, static_cast<int>(std::ceil((xmin - spec.origin.x()) / a - 0.5)));
    const int i1 =
        std::min(nx - 1, static_cast<int>(std::floor((xmax - spec.origin.x()) / a - 0.5)));
    const int j0 = std::max(0, static_cast<int>(std::ceil((ymin - spec.origin.y()) / a - 0.5)));
    const int j1 =
        std::min(ny - 1, static_cast<int>(std::floor((ymax - spec.origin.y()) / a - 0.5)));
    for (int j = j0; j <= j1; ++j) {
      const double y = spec.origin.y() + (j + 0.5) * a;
      for (int i = i0; i <= i1; ++i) {
        const double x = spec.origin.x() + (i + 0.5) * a;
        // Barycentric coordinates in xy; inclusive: a hit on an edge or vertex counts.
        const double l1 =
            ((x - p[0].x()) * (p[2].y() - p[0].y()) - (p[2].x() - p[0].x()) * (y - p[0].y())) /
            area2;
        const double l2 =
            ((p[1].x() - p[0].x()) * (y - p[0].y()) - (x - p[0].x()) * (p[1].y() - p[0].y())) /
            area2;
        const double l0 = 1.0 - l1 - l2;
        if (l0 < 0 || l1 < 0 || l2 < 0) continue;
        const double z = l0 * p[0].z() + l1 * p[1].z() + l2 * p[2].z();
        hits.emplace_back(static_cast<uint32_t>(i + nx * j), z);
      }
    }
  }
  std::sort(hits.begin(), hits.end());

  std::vector<std::vector<ZRun>> columns(static_cast<size_t>(nx) * ny);
  // First voxel whose centre lies strictly above z: oz + (k + ½) a > z.
  const auto firstAbove = [&](double z) {
    const double k = std::floor((z - spec.origin.z()) / a - 0.5) + 1.0;
    return static_cast<int32_t>(std::clamp(k, 0.0, static_cast<double>(nz)));
  };
  for (size_t h = 0; h < hits.size();) {
    size_t end = h;
    while (end < hits.size() && hits[end].first == hits[h].first)
      ++end;
    auto& runs = columns[hits[h].first];
    // Voxels above hit 2m and not above hit 2m+1 have an odd count below; an odd total
    // leaves the voxels above the last hit inside, as the reference does.
    for (size_t m = h; m < end; m += 2) {
      const int32_t begin = firstAbove(hits[m].second);
      const int32_t stop = m + 1 < end ? firstAbove(hits[m + 1].second) : nz;
      if (stop <= begin) continue;
      if (!runs.empty() && runs.back().end >= begin)
        runs.back().end = std::max(runs.back().end, stop);
      else
        runs.push_back({begin, stop});
    }
    h = end;
  }
  return VoxelGrid(spec, columns);
}

}  // namespace tvm
