#pragma once
// Voxelization of every frame of a sequence (issue #5 step 1), in parallel over frames: the
// parity rays for watertight meshes, the fast winding number for anything else, chosen per
// frame from its topology unless forced.
#include <string>
#include <string_view>
#include <vector>

#include "pipeline/model/enum_names.h"
#include "pipeline/model/progress.h"
#include "pipeline/model/sequence.h"
#include "pipeline/track/voxel_grid.h"
#include "pipeline/track/winding_voxelizer.h"

namespace tvm {

enum class InsideTest { Automatic, Parity, WindingNumber };
// "auto", "parity", "winding".
const EnumNames<InsideTest>& insideTestNames();
std::string_view toString(InsideTest test);
// Throws Error naming the text and the accepted names.
InsideTest insideTestFromString(std::string_view name);

struct VoxelizerOptions {
  int resolution = 512;  // voxels along the longest side of the bounding box
  // true: one voxel size for every frame, the reference's for the largest frame (each frame's
  // grid starts at its own box minimum). false: every frame on the reference tracker's own
  // per-frame grid (gridSpecForMesh), so parity voxels match the reference's bit for bit.
  bool sequenceVoxelSize = true;
  // With sequenceVoxelSize: this voxel size instead of the frames' own largest box's (0), so
  // the segments of a long sequence (tvm track --segments) share the whole sequence's.
  double sharedVoxelSize = 0;
  InsideTest insideTest = InsideTest::Automatic;
  double beta = 2.0;  // fast winding number accuracy
};

// One frame with the given test (Automatic: parity when watertight).
VoxelGrid voxelizeMesh(const Mesh& mesh, const GridSpec& spec, InsideTest test, double beta = 2.0);

// One frame at a time, as tracking consumes them (so an interrupted run has voxelized only
// what it used): the shared voxel size is found once from every frame's box.
class FrameVoxelizer {
 public:
  // The sequence is referenced: it must outlive this object.
  FrameVoxelizer(const Sequence& sequence, const VoxelizerOptions& options);
  size_t frameCount() const { return sequence_->frames.size(); }
  // Thread-safe.
  GridSpec spec(size_t frame) const;
  InsideTest testFor(size_t frame) const;  // Parity or WindingNumber
  VoxelGrid voxelize(size_t frame) const;
  double sharedVoxelSize() const { return sharedVoxelSize_; }

 private:
  const Sequence* sequence_;
  VoxelizerOptions options_;
  double sharedVoxelSize_ = 0;
};

struct SequenceVoxels {
  std::vector<VoxelGrid> grids;      // one per frame
  std::vector<InsideTest> testUsed;  // Parity or WindingNumber, per frame
  double voxelSize = 0;              // the shared size, or frame 0's when per frame
};

// Throws Cancelled when `progress` returns false.
SequenceVoxels voxelizeSequence(const Sequence& sequence, const VoxelizerOptions& options,
                                const Progress& progress = {});

}  // namespace tvm
