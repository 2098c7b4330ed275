#pragma once
// What `tvm info` and the GUI's status bar say about a sequence: sizes, ranges and topology.
#include <cstdint>
#include <vector>

#include "pipeline/model/mesh_topology.h"
#include "pipeline/model/sequence.h"

namespace tvm {

template <typename T>
struct Range {
  T min{};
  T max{};
};

struct SequenceSummary {
  int frames = 0;
  double fps = 0;
  Range<int64_t> vertices;
  Range<int64_t> triangles;
  // True when any two consecutive frames differ in vertex count or triangle list.
  bool connectivityChanges = false;
  int centersPerFrame = 0;                              // 0: not tracked
  Eigen::Vector3f boundsMin = Eigen::Vector3f::Zero();  // over all frames
  Eigen::Vector3f boundsMax = Eigen::Vector3f::Zero();
  Range<int64_t> boundaryEdges;
  Range<int64_t> components;
  Range<int64_t> nonManifoldEdges;
  Range<int64_t> degenerateTriangles;
  std::vector<MeshTopology> perFrame;

  bool watertight() const { return boundaryEdges.max == 0 && nonManifoldEdges.max == 0; }
};

// Analyses every frame in parallel.
SequenceSummary summarize(const Sequence& sequence);

}  // namespace tvm
