#include "pipeline/model/sequence_summary.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <limits>

namespace tvm {

namespace {

template <typename T, typename Get>
Range<T> rangeOf(size_t n, Get get) {
  Range<T> range{get(0), get(0)};
  for (size_t i = 1; i < n; ++i) {
    range.min = std::min(range.min, get(i));
    range.max = std::max(range.max, get(i));
  }
  return range;
}

}  // namespace

SequenceSummary summarize(const Sequence& sequence) {
  SequenceSummary summary;
  const auto& frames = sequence.frames;
  summary.frames = sequence.frameCount();
  summary.fps = sequence.fps;
  summary.centersPerFrame = sequence.centersPerFrame();
  if (frames.empty()) return summary;

  summary.perFrame.resize(frames.size());
  tbb::parallel_for(size_t{0}, frames.size(), [&](size_t f) {
    summary.perFrame[f] = analyzeTopology(Mesh{frames[f].vertices, frames[f].triangles});
  });

  const size_t n = frames.size();
  summary.vertices =
      rangeOf<int64_t>(n, [&](size_t f) { return int64_t(frames[f].vertices.rows()); });
  summary.triangles =
      rangeOf<int64_t>(n, [&](size_t f) { return int64_t(frames[f].triangles.rows()); });
  const auto& topo = summary.perFrame;
  summary.boundaryEdges = rangeOf<int64_t>(n, [&](size_t f) { return topo[f].boundaryEdges; });
  summary.components = rangeOf<int64_t>(n, [&](size_t f) { return topo[f].components; });
  summary.nonManifoldEdges =
      rangeOf<int64_t>(n, [&](size_t f) { return topo[f].nonManifoldEdges; });
  summary.degenerateTriangles =
      rangeOf<int64_t>(n, [&](size_t f) { return topo[f].degenerateTriangles; });

  summary.boundsMin = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  summary.boundsMax = Eigen::Vector3f::Constant(std::numeric_limits<float>::lowest());
  for (size_t f = 0; f < n; ++f) {
    const auto& v = frames[f].vertices;
    if (v.rows() == 0) continue;
    summary.boundsMin = summary.boundsMin.cwiseMin(v.colwise().minCoeff().transpose());
    summary.boundsMax = summary.boundsMax.cwiseMax(v.colwise().maxCoeff().transpose());
    if (f > 0) {
      const auto& prev = frames[f - 1];
      if (prev.vertices.rows() != v.rows() || prev.triangles.rows() != frames[f].triangles.rows() ||
          prev.triangles != frames[f].triangles)
        summary.connectivityChanges = true;
    }
  }
  return summary;
}

}  // namespace tvm
