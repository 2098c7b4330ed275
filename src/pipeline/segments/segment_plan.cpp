#include "pipeline/segments/segment_plan.h"

#include <string>

#include "pipeline/model/error.h"

namespace tvm {

std::vector<SegmentRange> planSegments(size_t frameCount, size_t segments, size_t overlap) {
  if (segments < 1) throw Error("track: --segments must be at least 1");
  if (segments > 1 && overlap < 1)
    throw Error("track: --overlap must be at least 1 frame to stitch segments");
  std::vector<SegmentRange> plan(segments);
  for (size_t k = 0; k < segments; ++k) {
    plan[k].first = k * frameCount / segments;
    plan[k].end = k + 1 < segments ? (k + 1) * frameCount / segments + overlap : frameCount;
  }
  // Each segment needs a frame of its own beside its overlap with the next.
  const size_t shortest = frameCount / segments;
  if (segments > 1 && (shortest < overlap + 1 || plan[segments - 2].end > frameCount))
    throw Error("track: " + std::to_string(frameCount) + " frames are too few for " +
                std::to_string(segments) + " segments overlapping by " + std::to_string(overlap) +
                " (each needs at least " + std::to_string(overlap + 1) + " frames)");
  return plan;
}

}  // namespace tvm
