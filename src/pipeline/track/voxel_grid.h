#pragma once
// A binary voxel grid stored compactly as runs of inside voxels along z, one list of runs per
// (x, y) column. Solid shapes have few runs per column, so a 512³ grid of a body costs a few
// megabytes instead of 16 MB of bits, and the voxels are visited in a fixed order.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "pipeline/model/geometry.h"

namespace tvm {

// Where a grid sits: voxel (i, j, k) has its centre at origin + (i + ½, j + ½, k + ½) · voxelSize.
struct GridSpec {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  double voxelSize = 1.0;
  Eigen::Vector3i dims = Eigen::Vector3i::Zero();

  Eigen::Vector3d voxelCenter(int i, int j, int k) const {
    return origin + voxelSize * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5);
  }
};

// The reference tracker's grid, bit for bit, computed as it does in float32 from the float
// vertices: box minimum and maximum, extent = f32(max − min) per axis, voxel size
// a = f32(longest extent / resolution), dims = ceil(f32(extent / a)) per axis (at least 1;
// the reference makes 0 for a flat axis), origin at the box minimum. The rounding matters: the
// exact (double) extent of a float box can exceed its float32 extent, which gave 513 voxels
// where the reference has 512.
GridSpec gridSpecForMesh(const Mesh& mesh, int resolution);
// The same rules with the voxel size given (one size for a whole sequence); the size is
// rounded to float32, the precision every grid is sampled in.
GridSpec gridSpecForVoxelSize(const Mesh& mesh, double voxelSize);
// The reference's voxel size for a box whose longest float32 extent is `longestSide`:
// f32(longestSide / resolution).
double referenceVoxelSize(double longestSide, int resolution);
// Longest float32 extent of the mesh's bounding box (0 for an empty mesh).
double longestSide(const Mesh& mesh);

// Inside voxels k in [begin, end) of one column.
struct ZRun {
  int32_t begin = 0;
  int32_t end = 0;
};

class VoxelGrid {
 public:
  VoxelGrid() = default;
  // `columnRuns[i + dims.x · j]` holds column (i, j)'s runs, sorted, disjoint, non-empty.
  VoxelGrid(const GridSpec& spec, const std::vector<std::vector<ZRun>>& columnRuns);

  const GridSpec& spec() const { return spec_; }
  bool inside(int i, int j, int k) const;
  int64_t occupiedCount() const { return occupied_; }
  int64_t runCount() const { return static_cast<int64_t>(runs_.size()); }

  // Calls f(i, j, k) for every inside voxel, x fastest over columns, then z within a column.
  template <typename F>
  void forEachOccupied(F&& f) const {
    const int nx = spec_.dims.x();
    for (size_t c = 0; c + 1 < columnStart_.size(); ++c) {
      const int i = static_cast<int>(c) % nx, j = static_cast<int>(c) / nx;
      for (uint32_t r = columnStart_[c]; r < columnStart_[c + 1]; ++r)
        for (int k = runs_[r].begin; k < runs_[r].end; ++k)
          f(i, j, k);
    }
  }

  // Calls f(i, j, run) for every run of inside voxels of every column (i, j), in
  // forEachOccupied order.
  template <typename F>
  void forEachRun(F&& f) const {
    const int nx = spec_.dims.x();
    for (size_t c = 0; c + 1 < columnStart_.size(); ++c)
      for (uint32_t r = columnStart_[c]; r < columnStart_[c + 1]; ++r)
        f(static_cast<int>(c) % nx, static_cast<int>(c) / nx, runs_[r]);
  }

  // Integer coordinates of the inside voxels in forEachOccupied order (#occupied × 3).
  Eigen::Matrix<int32_t, Eigen::Dynamic, 3, Eigen::RowMajor> occupiedVoxels() const;
  // Their centres, in the same order.
  Points occupiedCenters() const;

  bool operator==(const VoxelGrid& other) const;

 private:
  GridSpec spec_;
  std::vector<uint32_t> columnStart_;  // dims.x · dims.y + 1 offsets into runs_
  std::vector<ZRun> runs_;
  int64_t occupied_ = 0;
};

// Runs of the true entries of a column of flags.
std::vector<ZRun> runsFromFlags(const std::vector<uint8_t>& flags);

}  // namespace tvm
