#include "pipeline/track/voxel_grid.h"

#include <algorithm>
#include <cmath>

namespace tvm {

double longestSide(const Mesh& mesh) {
  if (mesh.vertices.rows() == 0) return 0.0;
  const Eigen::Vector3f extent =
      mesh.vertices.colwise().maxCoeff() - mesh.vertices.colwise().minCoeff();
  return static_cast<double>(extent.maxCoeff());
}

GridSpec gridSpecForVoxelSize(const Mesh& mesh, double voxelSize) {
  GridSpec spec;
  const float a = voxelSize > 0 ? static_cast<float>(voxelSize) : 1.0f;
  spec.voxelSize = a;
  if (mesh.vertices.rows() == 0) return spec;
  const Eigen::Vector3f lo = mesh.vertices.colwise().minCoeff();
  const Eigen::Vector3f hi = mesh.vertices.colwise().maxCoeff();
  spec.origin = lo.cast<double>();
  for (int axis = 0; axis < 3; ++axis) {
    // Both steps in float32, as the reference: rounding either in double can add a layer.
    const float extent = hi[axis] - lo[axis];
    const float cells = extent / a;
    spec.dims[axis] = std::max(1, static_cast<int>(std::ceil(cells)));
  }
  return spec;
}

double referenceVoxelSize(double longestSide, int resolution) {
  return static_cast<float>(longestSide) / static_cast<float>(std::max(1, resolution));
}

GridSpec gridSpecForMesh(const Mesh& mesh, int resolution) {
  const double side = longestSide(mesh);
  return gridSpecForVoxelSize(mesh, side > 0 ? referenceVoxelSize(side, resolution) : 1.0);
}

VoxelGrid::VoxelGrid(const GridSpec& spec, const std::vector<std::vector<ZRun>>& columnRuns)
    : spec_(spec) {
  columnStart_.reserve(columnRuns.size() + 1);
  columnStart_.push_back(0);
  for (const auto& column : columnRuns) {
    for (const ZRun& run : column) {
      runs_.push_back(run);
      occupied_ += run.end - run.begin;
    }
    columnStart_.push_back(static_cast<uint32_t>(runs_.size()));
  }
}

bool VoxelGrid::inside(int i, int j, int k) const {
  if (i < 0 || j < 0 || k < 0 || i >= spec_.dims.x() || j >= spec_.dims.y() || k >= spec_.dims.z())
    return false;
  const size_t c = static_cast<size_t>(i) + static_cast<size_t>(spec_.dims.x()) * j;
  for (uint32_t r = columnStart_[c]; r < columnStart_[c + 1]; ++r)
    if (k >= runs_[r].begin && k < runs_[r].end) return true;
  return false;
}

Eigen::Matrix<int32_t, Eigen::Dynamic, 3, Eigen::RowMajor> VoxelGrid::occupiedVoxels() const {
  Eigen::Matrix<int32_t, Eigen::Dynamic, 3, Eigen::RowMajor> voxels(occupied_, 3);
  Eigen::Index row = 0;
  forEachOccupied([&](int i, int j, int k) { voxels.row(row++) << i, j, k; });
  return voxels;
}

Points VoxelGrid::occupiedCenters() const {
  Points centers(occupied_, 3);
  Eigen::Index row = 0;
  forEachOccupied([&](int i, int j, int k) {
    centers.row(row++) = spec_.voxelCenter(i, j, k).cast<float>().transpose();
  });
  return centers;
}

bool VoxelGrid::operator==(const VoxelGrid& other) const {
  const auto sameRuns =
      std::equal(runs_.begin(), runs_.end(), other.runs_.begin(), other.runs_.end(),
                 [](const ZRun& a, const ZRun& b) { return a.begin == b.begin && a.end == b.end; });
  return spec_.dims == other.spec_.dims && spec_.origin == other.spec_.origin &&
         spec_.voxelSize == other.spec_.voxelSize && columnStart_ == other.columnStart_ && sameRuns;
}

std::vector<ZRun> runsFromFlags(const std::vector<uint8_t>& flags) {
  std::vector<ZRun> runs;
  const int n = static_cast<int>(flags.size());
  for (int k = 0; k < n;) {
    if (!flags[k]) {
      ++k;
      continue;
    }
    const int begin = k;
    while (k < n && flags[k])
      ++k;
    runs.push_back({begin, k});
  }
  return runs;
}

}  // namespace tvm
