#include "pipeline/track/voxel_components.h"

#include <numeric>

namespace tvm {
namespace {

// A z run of consecutive inside voxels in one column: voxels [first, first + length).
struct Run {
  int32_t i, j, k0, k1;  // column and z range [k0, k1)
  int64_t first;
};

std::vector<Run> runsOf(const VoxelCoords& c) {
  std::vector<Run> runs;
  for (Eigen::Index v = 0; v < c.rows(); ++v) {
    if (!runs.empty()) {
      Run& r = runs.back();
      if (r.i == c(v, 0) && r.j == c(v, 1) && r.k1 == c(v, 2)) {
        ++r.k1;
        continue;
      }
    }
    runs.push_back({c(v, 0), c(v, 1), c(v, 2), c(v, 2) + 1, v});
  }
  return runs;
}

struct Components {
  std::vector<int32_t> parent;
  int32_t find(int32_t a) {
    while (parent[a] != a)
      a = parent[a] = parent[parent[a]];
    return a;
  }
  void join(int32_t a, int32_t b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

// Joins the runs of column `a` with the overlapping runs of column `b` (both sorted by z).
void joinColumns(const std::vector<Run>& runs, int32_t a0, int32_t a1, int32_t b0, int32_t b1,
                 Components& components) {
  for (int32_t a = a0, b = b0; a < a1 && b < b1;) {
    if (runs[a].k0 < runs[b].k1 && runs[b].k0 < runs[a].k1) components.join(a, b);
    if (runs[a].k1 < runs[b].k1)
      ++a;
    else
      ++b;
  }
}

// Per run, the size of its component.
std::vector<int64_t> runComponentSizes(const std::vector<Run>& runs, const GridSpec& spec) {
  const int nx = spec.dims.x(), ny = spec.dims.y();
  // The runs come column by column (x fastest, then y): each column's range of runs.
  std::vector<int32_t> start(static_cast<size_t>(nx) * ny + 1, 0);
  for (const Run& r : runs)
    ++start[static_cast<size_t>(r.i) + static_cast<size_t>(nx) * r.j + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  Components components{std::vector<int32_t>(runs.size())};
  std::iota(components.parent.begin(), components.parent.end(), 0);
  const auto column = [&](int i, int j) {
    return static_cast<size_t>(i) + static_cast<size_t>(nx) * j;
  };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const size_t c = column(i, j);
      if (start[c] == start[c + 1]) continue;
      if (i + 1 < nx)
        joinColumns(runs, start[c], start[c + 1], start[c + 1], start[c + 2], components);
      if (j + 1 < ny) {
        const size_t up = column(i, j + 1);
        joinColumns(runs, start[c], start[c + 1], start[up], start[up + 1], components);
      }
    }
  std::vector<int64_t> size(runs.size(), 0);
  for (size_t r = 0; r < runs.size(); ++r)
    size[components.find(static_cast<int32_t>(r))] += runs[r].k1 - runs[r].k0;
  std::vector<int64_t> out(runs.size());
  for (size_t r = 0; r < runs.size(); ++r)
    out[r] = size[components.find(static_cast<int32_t>(r))];
  return out;
}

}  // namespace

std::vector<int64_t> componentSizes(const VoxelSet& voxels) {
  const std::vector<Run> runs = runsOf(voxels.coords);
  const std::vector<int64_t> sizes = runComponentSizes(runs, voxels.spec);
  std::vector<int64_t> out(static_cast<size_t>(voxels.coords.rows()));
  for (size_t r = 0; r < runs.size(); ++r)
    for (int64_t v = runs[r].first; v < runs[r].first + (runs[r].k1 - runs[r].k0); ++v)
      out[static_cast<size_t>(v)] = sizes[r];
  return out;
}

VoxelSet withoutSmallComponents(VoxelSet voxels, int64_t minVoxels) {
  if (minVoxels <= 1) return voxels;
  const std::vector<int64_t> sizes = componentSizes(voxels);
  Eigen::Index kept = 0;
  for (int64_t s : sizes)
    kept += s >= minVoxels;
  if (kept == voxels.coords.rows()) return voxels;
  VoxelSet out;
  out.spec = voxels.spec;
  out.coords.resize(kept, 3);
  out.centers.resize(kept, 3);
  Eigen::Index row = 0;
  for (Eigen::Index v = 0; v < voxels.coords.rows(); ++v)
    if (sizes[static_cast<size_t>(v)] >= minVoxels) {
      out.coords.row(row) = voxels.coords.row(v);
      out.centers.row(row++) = voxels.centers.row(v);
    }
  return out;
}

}  // namespace tvm
