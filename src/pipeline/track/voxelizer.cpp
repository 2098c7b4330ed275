#include "pipeline/track/voxelizer.h"

#include <algorithm>

#include "pipeline/formats/parallel_frames.h"
#include "pipeline/model/error.h"
#include "pipeline/model/mesh_topology.h"
#include "pipeline/track/parity_voxelizer.h"

namespace tvm {

const EnumNames<InsideTest>& insideTestNames() {
  static constexpr EnumName<InsideTest> kNames[] = {{InsideTest::Automatic, "auto"},
                                                    {InsideTest::Parity, "parity"},
                                                    {InsideTest::WindingNumber, "winding"}};
  static constexpr EnumNames<InsideTest> kTable{"inside test", kNames, {}};
  return kTable;
}

std::string_view toString(InsideTest test) {
  return insideTestNames().name(test);
}

InsideTest insideTestFromString(std::string_view name) {
  return insideTestNames().parse(name);
}

VoxelGrid voxelizeMesh(const Mesh& mesh, const GridSpec& spec, InsideTest test, double beta) {
  if (test == InsideTest::Automatic)
    test = analyzeTopology(mesh).watertight() ? InsideTest::Parity : InsideTest::WindingNumber;
  return test == InsideTest::Parity ? voxelizeByParity(mesh, spec)
                                    : voxelizeByWindingNumber(mesh, spec, beta);
}

namespace {

Mesh meshOf(const Frame& frame) {
  return Mesh{frame.vertices, frame.triangles};
}

}  // namespace

FrameVoxelizer::FrameVoxelizer(const Sequence& sequence, const VoxelizerOptions& options)
    : sequence_(&sequence), options_(options) {
  double longest = 0;
  for (const Frame& frame : sequence.frames)
    longest = std::max(longest, longestSide(meshOf(frame)));
  // The reference's voxel size for the largest frame, whose shared grid is then its own.
  sharedVoxelSize_ = longest > 0 ? referenceVoxelSize(longest, options.resolution) : 1.0;
  if (options.sharedVoxelSize > 0) sharedVoxelSize_ = options.sharedVoxelSize;
}

GridSpec FrameVoxelizer::spec(size_t f) const {
  const Mesh mesh = meshOf(sequence_->frames.at(f));
  return options_.sequenceVoxelSize ? gridSpecForVoxelSize(mesh, sharedVoxelSize_)
                                    : gridSpecForMesh(mesh, options_.resolution);
}

InsideTest FrameVoxelizer::testFor(size_t f) const {
  if (options_.insideTest != InsideTest::Automatic) return options_.insideTest;
  return analyzeTopology(meshOf(sequence_->frames.at(f))).watertight() ? InsideTest::Parity
                                                                       : InsideTest::WindingNumber;
}

VoxelGrid FrameVoxelizer::voxelize(size_t f) const {
  return voxelizeMesh(meshOf(sequence_->frames.at(f)), spec(f), testFor(f), options_.beta);
}

SequenceVoxels voxelizeSequence(const Sequence& sequence, const VoxelizerOptions& options,
                                const Progress& progress) {
  const size_t n = sequence.frames.size();
  const FrameVoxelizer voxelizer(sequence, options);
  SequenceVoxels out;
  out.grids.resize(n);
  out.testUsed.resize(n);
  forEachFrameInParallel(
      n,
      [&](size_t f) {
        out.testUsed[f] = voxelizer.testFor(f);
        out.grids[f] = voxelizeMesh(meshOf(sequence.frames[f]), voxelizer.spec(f), out.testUsed[f],
                                    options.beta);
      },
      progress, "voxelizing");
  out.voxelSize = n == 0 ? 0.0 : out.grids.front().spec().voxelSize;
  return out;
}

}  // namespace tvm
