#include "pipeline/track/voxelizer.h"

#include <tbb/parallel_for.h>

#include <algorithm>

#include "pipeline/formats/parallel_frames.h"
#include "pipeline/model/error.h"
#include "pipeline/model/mesh_topology.h"
#include "pipeline/track/fast_winding_number.h"
#include "pipeline/track/parity_voxelizer.h"

namespace tvm {

std::string insideTestName(InsideTest test) {
  switch (test) {
    case InsideTest::Automatic:
      return "auto";
    case InsideTest::Parity:
      return "parity";
    case InsideTest::WindingNumber:
      return "winding";
  }
  return "auto";
}

InsideTest parseInsideTest(const std::string& name) {
  for (InsideTest t : {InsideTest::Automatic, InsideTest::Parity, InsideTest::WindingNumber})
    if (insideTestName(t) == name) return t;
  throw Error("unknown inside test '" + name + "' (expected auto, parity or winding)");
}

VoxelGrid voxelizeByWindingNumber(const Mesh& mesh, const GridSpec& spec, double beta) {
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

VoxelGrid voxelizeMesh(const Mesh& mesh, const GridSpec& spec, InsideTest test, double beta) {
  if (test == InsideTest::Automatic)
    test = analyzeTopology(mesh).watertight() ? InsideTest::Parity : InsideTest::WindingNumber;
  return test == InsideTest::Parity ? voxelizeByParity(mesh, spec)
                                    : voxelizeByWindingNumber(mesh, spec, beta);
}

SequenceVoxels voxelizeSequence(const Sequence& sequence, const VoxelizerOptions& options,
                                const Progress& progress) {
  const size_t n = sequence.frames.size();
  std::vector<Mesh> meshes(n);
  double shared = 0;
  for (size_t f = 0; f < n; ++f) {
    meshes[f].vertices = sequence.frames[f].vertices;
    meshes[f].triangles = sequence.frames[f].triangles;
    shared = std::max(shared, longestSide(meshes[f]));
  }
  shared /= std::max(1, options.resolution);
  SequenceVoxels out;
  out.grids.resize(n);
  out.testUsed.resize(n);
  forEachFrameInParallel(
      n,
      [&](size_t f) {
        const GridSpec spec = options.sequenceVoxelSize
                                  ? gridSpecForVoxelSize(meshes[f], shared)
                                  : gridSpecForMesh(meshes[f], options.resolution);
        InsideTest test = options.insideTest;
        if (test == InsideTest::Automatic)
          test = analyzeTopology(meshes[f]).watertight() ? InsideTest::Parity
                                                         : InsideTest::WindingNumber;
        out.testUsed[f] = test;
        out.grids[f] = voxelizeMesh(meshes[f], spec, test, options.beta);
      },
      progress, "voxelizing");
  out.voxelSize = n == 0 ? 0.0 : out.grids.front().spec().voxelSize;
  return out;
}

}  // namespace tvm
