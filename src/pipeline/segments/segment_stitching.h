#pragma once
// One tracking of a whole sequence from the trackings of its overlapping segments
// (segment_plan.h): segment k + 1's centers put in segment k's order by the optimal
// assignment over their overlap (center_matching.h), each seam relaxed (seam_relaxation.h),
// and the per-center transforms of the frames a relaxation changed fitted again.
#include <vector>

#include "pipeline/model/geometry.h"
#include "pipeline/segments/seam_relaxation.h"
#include "pipeline/segments/segment_plan.h"

namespace tvm {

struct SegmentTracking {
  SegmentRange range;
  std::vector<Points> centers;                          // per frame of the segment, K × 3
  std::vector<std::vector<RigidTransform>> transforms;  // per frame, from its previous frame
};

struct StitchedTracking {
  std::vector<Points> centers;  // per frame of the whole sequence
  std::vector<std::vector<RigidTransform>> transforms;
  std::vector<std::vector<int>> order;  // per segment: its row that became center i
  std::vector<SeamFigures> seams;       // one per seam, in order
};

// The segments in order, as planSegments made their ranges. Throws Error when they do not
// tile a sequence that way or their center counts differ.
StitchedTracking stitchSegments(const std::vector<SegmentTracking>& segments);

// Per-center rigid motion from frame `from` to `to` (K × 3 each): the Kabsch fit of the
// center's `neighbours` nearest centers in `from` (itself included), as a tracker's
// transform file holds it.
std::vector<RigidTransform> neighbourhoodTransforms(const Points& from, const Points& to,
                                                    int neighbours = 8);

}  // namespace tvm
